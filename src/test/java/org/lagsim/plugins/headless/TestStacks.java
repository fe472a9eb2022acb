package org.lagsim.plugins.headless;

import ij.CompositeImage;
import ij.ImagePlus;
import ij.ImageStack;
import ij.process.LUT;
import ij.process.ShortProcessor;
import org.lagsim.layout.RawOrder;
import org.lagsim.testdata.RawSim;

import java.awt.Color;

/** Raw SIM hyperstacks for the plugin tests: C channels x Z slices x T frames, 9 planes per SIM frame in Z. */
final class TestStacks {
    static final double PIXEL_UM = 0.065;

    private TestStacks() {}

    /**
     * Slice z = 1 (0-based) is in focus, the others blurred; each channel has its own beads.
     * Calibrated for the 100X lens (65 nm pixels); channel colours green and magenta.
     */
    static ImagePlus hyperstack(String title, int channels, int slices, int frames, int size, RawOrder order) {
        ImageStack st = new ImageStack(size, size);
        float[][][][] planes = new float[channels][slices][][];
        for (int c = 0; c < channels; c++)
            for (int z = 0; z < slices; z++) {
                RawSim sim = new RawSim();
                sim.size = size;
                sim.seed = 11 + c;
                sim.angle0 = 0.3 + 0.2 * c;
                sim.psfSigmaPx = c == 0 ? 1.14 : 1.3;
                sim.defocusSigmaPx = slices > 1 && z != 1 ? 2.5 : 0;
                planes[c][z] = sim.frame(order);
            }
        for (int t = 0; t < frames; t++)
            for (int z = 0; z < slices; z++)
                for (int k = 0; k < 9; k++)
                    for (int c = 0; c < channels; c++) {
                        float[] p = planes[c][z][k];
                        short[] s = new short[p.length];
                        // a little bleaching over time, so frames differ
                        double f = Math.pow(0.97, t);
                        for (int i = 0; i < p.length; i++) s[i] = (short) Math.min(65535, Math.round(100 + (p[i] - 100) * f));
                        st.addSlice("c" + c + " z" + z + " p" + k + " t" + t, new ShortProcessor(size, size, s, null));
                    }
        ImagePlus imp = new ImagePlus(title, st);
        imp.setDimensions(channels, slices * 9, frames);
        imp.setOpenAsHyperStack(true);
        imp.getCalibration().pixelWidth = PIXEL_UM;
        imp.getCalibration().pixelHeight = PIXEL_UM;
        imp.getCalibration().setUnit("um");
        if (channels > 1) {
            CompositeImage ci = new CompositeImage(imp, CompositeImage.COMPOSITE);
            ci.setChannelLut(LUT.createLutFromColor(Color.green), 1);
            ci.setChannelLut(LUT.createLutFromColor(Color.magenta), 2);
            return ci;
        }
        return imp;
    }
}
