package org.lagsim.ij;

import ij.ImagePlus;
import ij.ImageStack;
import ij.process.FloatProcessor;
import org.lagsim.batch.Cancellation;
import org.lagsim.batch.ProgressListener;
import org.lagsim.batch.StackReconstruction;
import org.lagsim.recon.FilterSettings;
import org.lagsim.simulate.SimulatedStack;
import pl.edu.icm.jlargearrays.ConcurrencyUtils;

import java.awt.Rectangle;

/**
 * The Fiji commands' code path on a simulated stack, for the command line's benchmark (which times
 * it and keeps no ImageJ code of its own): a raw ImagePlus through IjReconstruction, as Fast LAG SIM
 * and the LAG SIM dialog run it, with JTransforms at its own threading as Fiji leaves it, and the
 * Parameter chooser's Test! on a 256 px region.
 */
public final class PluginTimings {
    private final SimulatedStack stack;
    private final LagSimSettings settings;
    private final LagSimSettings[] tests;
    private final Rectangle roi;
    private ImagePlus one, all;

    public PluginTimings(SimulatedStack stack, FilterSettings filters) {
        this.stack = stack;
        settings = LagSimSettings.custom(stack.optics(), stack.cameraOffset(), filters);
        settings.estimationSlice = 1;
        settings.estimationFrame = 1;
        // As a user does: each Test! with another Wiener parameter.
        tests = new LagSimSettings[] {settings.copy(), settings.copy()};
        tests[0].filters = filters.toBuilder().wienerParameter(filters.wienerParameter() * 2).build();
        tests[1].filters = filters;
        int size = stack.width();
        roi = new Rectangle((size - 256) / 2, (size - 256) / 2, 256, 256);
    }

    /**
     * One run of every frame through IjReconstruction with JTransforms' threads as in Fiji; the time
     * between the first and the last frame done, per frame (the estimation before the frames, which
     * varies from run to run more than a frame costs, stays out).
     */
    public double perFrameMs() {
        if (all == null) all = image(stack.nFrames());
        long[] firstLast = {-1, -1};
        ProgressListener times = new ProgressListener() {
            @Override
            public synchronized void progress(double fraction, double etaSeconds, String status) {
                if (!status.startsWith("reconstructed")) return;
                long now = System.nanoTime();
                if (firstLast[0] < 0) firstLast[0] = now;
                firstLast[1] = now;
            }

            @Override
            public void log(String line) {}
        };
        int threads = ConcurrencyUtils.getNumberOfThreads();
        ConcurrencyUtils.setNumberOfThreads(ConcurrencyUtils.getNumberOfProcessors());
        try {
            IjReconstruction.reconstruct(all, settings, false, null, false, StackReconstruction.QualityGate.ALWAYS, times, Cancellation.NEVER);
        } catch (java.io.IOException e) {
            throw new java.io.UncheckedIOException(e);
        } finally {
            ConcurrencyUtils.setNumberOfThreads(threads);
        }
        return (firstLast[1] - firstLast[0]) / 1e6 / (all.getNFrames() - 1);
    }

    /** The Parameter chooser's first Test! on the first frame (it estimates); later ones only rebuild the filter. */
    public void firstParameterTest() {
        one = image(1);
        ParameterTest.run(one, settings, 1, 1, 1, roi);
    }

    /** Test! again, with the Wiener parameter doubled (even i) or as first tested (odd i). */
    public void parameterTest(int i) { ParameterTest.run(one, tests[i % 2], 1, 1, 1, roi); }

    /** The first frames of the stack as a raw ImagePlus: 9 slices (the angle/phase planes) x frames. */
    private ImagePlus image(int frames) {
        ImageStack st = new ImageStack(stack.width(), stack.height());
        for (int t = 0; t < frames; t++)
            for (float[] plane : stack.framePlanes(t)) st.addSlice(new FloatProcessor(stack.width(), stack.height(), plane.clone()));
        ImagePlus imp = new ImagePlus("benchmark raw", st);
        imp.setDimensions(1, 9, frames);
        imp.getCalibration().pixelWidth = stack.optics().pixelNm() / 1000;
        imp.getCalibration().pixelHeight = stack.optics().pixelNm() / 1000;
        imp.getCalibration().setUnit("um");
        return imp;
    }
}
