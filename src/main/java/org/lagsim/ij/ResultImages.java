package org.lagsim.ij;

import ij.CompositeImage;
import ij.ImagePlus;
import ij.ImageStack;
import ij.measure.Calibration;
import ij.process.FloatProcessor;
import ij.process.LUT;
import org.lagsim.layout.RawLayout;

/**
 * Builds result hyperstacks (channels x slices x frames, 32-bit) from core float arrays, carrying
 * over what makes them usable: calibration with the pixel size divided by the sampling factor
 * (2 for SIM), the channel colours of the raw image, a CompositeImage for several channels, and
 * a text in the Info property documenting how the result was made.
 */
public final class ResultImages {
    private ResultImages() {}

    /**
     * @param frames one image per SIM frame in layout result order (c fastest, then z, then t)
     * @param scale output pixels per raw pixel along x and y (1 for widefield, 2 for SIM)
     */
    public static ImagePlus hyperstack(String title, ImagePlus source, RawLayout layout, float[][] frames, int width, int height,
                                       int scale, String info) {
        int nC = layout.channels(), nZ = layout.slices(), nT = layout.frames();
        if (frames.length != nC * nZ * nT)
            throw new IllegalArgumentException(frames.length + " result images for " + nC + "x" + nZ + "x" + nT + " SIM frames");
        ImageStack st = new ImageStack(width, height);
        for (int t = 0; t < nT; t++)
            for (int z = 0; z < nZ; z++)
                for (int c = 0; c < nC; c++) {
                    float[] px = frames[layout.resultIndex(c, z, t)];
                    st.addSlice(String.format("c%d z%d t%d", c + 1, z + 1, t + 1), new FloatProcessor(width, height, px));
                }
        ImagePlus imp = new ImagePlus(title, st);
        // new ImagePlus(title, stack) forgets dimensions: set them, the product matches by construction.
        imp.setDimensions(nC, nZ, nT);
        imp.setOpenAsHyperStack(nZ * nT * nC > 1);
        imp.setCalibration(scaled(source.getCalibration(), scale));
        if (info != null) imp.setProperty("Info", info);
        if (nC > 1) {
            CompositeImage ci = new CompositeImage(imp, CompositeImage.COMPOSITE);
            if (source.isComposite()) {
                CompositeImage src = (CompositeImage) source;
                ci.setMode(src.getMode());
                LUT[] luts = src.getLuts();
                for (int c = 0; c < nC && c < luts.length; c++) ci.setChannelLut(luts[c], c + 1);
            }
            for (int c = 1; c <= nC; c++) {
                ci.setPosition(c, 1, 1);
                ci.resetDisplayRange();
            }
            ci.setPosition(1, 1, 1);
            if (info != null) ci.setProperty("Info", info);
            return ci;
        }
        if (!source.getProcessor().isDefaultLut()) imp.setLut(source.getProcessor().getLut());
        imp.resetDisplayRange();
        return imp;
    }

    /** The raw calibration at a finer sampling: pixel sizes divided by scale, origin multiplied. */
    public static Calibration scaled(Calibration raw, int scale) {
        Calibration c = raw.copy();
        c.pixelWidth = raw.pixelWidth / scale;
        c.pixelHeight = raw.pixelHeight / scale;
        c.xOrigin = raw.xOrigin * scale;
        c.yOrigin = raw.yOrigin * scale;
        // Values are float reconstructions, not the camera's calibrated grey levels.
        c.disableDensityCalibration();
        return c;
    }
}
