package org.lagsim.ij;

import ij.ImagePlus;
import ij.ImageStack;
import ij.process.FloatProcessor;
import ij.process.ShortProcessor;
import org.junit.jupiter.api.Test;
import org.lagsim.batch.Cancellation;
import org.lagsim.batch.ProgressListener;
import org.lagsim.batch.ReconstructionRequest;
import org.lagsim.batch.StackReconstruction;
import org.lagsim.model.SimFrame;
import org.lagsim.recon.FilterSettings;
import org.lagsim.recon.ReconstructionPlan;
import org.lagsim.simulate.SimulatedStack;
import org.lagsim.simulate.SimulationSettings;
import org.lagsim.simulate.Simulator;

import static org.junit.jupiter.api.Assertions.*;

/**
 * A time series read from an ImagePlus on several threads, each finished frame's planes taking the
 * next frame's pixels: every result equals the reconstruction of its own frame read on its own,
 * and the image is left as it was (float and 16-bit data).
 */
class SimImagesSeriesTest {
    @Test
    void everyFrameOfASeriesIsItsOwnAndTheImageIsUnchanged() {
        int n = 64, frames = 7;
        SimulatedStack s = Simulator.simulate(SimulationSettings.preset("tirf100x").size(n).frames(frames).seed(11).build());
        for (boolean sixteenBit : new boolean[] {false, true}) {
            ImageStack st = new ImageStack(n, n);
            for (int t = 0; t < frames; t++)
                for (float[] p : s.framePlanes(t)) {
                    FloatProcessor fp = new FloatProcessor(n, n, p.clone());
                    st.addSlice(sixteenBit ? fp.convertToShortProcessor(false) : fp);
                }
            ImagePlus imp = new ImagePlus("series", st);
            imp.setDimensions(1, 9, frames);
            Object[] before = new Object[st.getSize()];
            for (int i = 0; i < before.length; i++) before[i] = sixteenBit ? ((short[]) st.getPixels(i + 1)).clone() : ((float[]) st.getPixels(i + 1)).clone();
            LagSimSettings set = LagSimSettings.custom(s.optics(), s.cameraOffset(), FilterSettings.DEFAULT);
            SimImages src = SimImages.of(imp, set.rawOrder, null);
            ReconstructionRequest req = set.request(1, false);
            StackReconstruction.Result r = StackReconstruction.run(src.layout(), src, req, StackReconstruction.QualityGate.ALWAYS, QUIET, Cancellation.NEVER);
            StackReconstruction.ChannelEstimate e = r.estimates.get(0);
            ReconstructionPlan plan = ReconstructionPlan.create(n, n, req.optics(0), e.parameters, e.filters);
            for (int t = 0; t < frames; t++) {
                SimFrame own = src.frame(0, 0, t);
                assertArrayEquals(plan.reconstruct(own, e.background), r.frames[t], 1e-3f * max(r.frames[t]),
                        (sixteenBit ? "16-bit" : "float") + " frame " + (t + 1) + " is not its own");
            }
            for (int i = 0; i < before.length; i++)
                if (sixteenBit) assertArrayEquals((short[]) before[i], (short[]) st.getPixels(i + 1), "plane " + (i + 1) + " changed");
                else assertArrayEquals((float[]) before[i], (float[]) st.getPixels(i + 1), "plane " + (i + 1) + " changed");
        }
    }

    private static final ProgressListener QUIET = new ProgressListener() {
        @Override public void progress(double fraction, double etaSeconds, String status) {}
        @Override public void log(String line) {}
    };

    private static float max(float[] a) {
        float m = 0;
        for (float v : a) m = Math.max(m, Math.abs(v));
        return m;
    }
}
