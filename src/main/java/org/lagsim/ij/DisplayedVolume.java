package org.lagsim.ij;

import ij.CompositeImage;
import ij.ImagePlus;
import ij.ImageStack;
import ij.measure.Calibration;
import ij.process.ColorProcessor;
import ij.process.ImageProcessor;
import ij.process.LUT;
import org.lagsim.fpb.FpbExporter;
import org.lagsim.fpb.RgbVolume;

/**
 * Turns any ImagePlus (8/16/32-bit, RGB, composite, hyperstack) into the RGB volume the user sees at one
 * time point: each shown channel through its LUT and display range, channels summed and clipped as
 * ImageJ's composite display does, then resampled to fit a size limit with the voxel size adjusted.
 */
public final class DisplayedVolume {

    private final RgbVolume volume;
    private final double[] voxelSize;
    private final String description;

    private DisplayedVolume(RgbVolume volume, double[] voxelSize, String description) {
        this.volume = volume;
        this.voxelSize = voxelSize;
        this.description = description;
    }

    /** The opaque RGB volume (alpha 255). */
    public RgbVolume volume() { return volume; }
    /** x, y, z voxel size in calibration units after resampling. */
    public double[] voxelSize() { return voxelSize.clone(); }
    /** One line on what was taken and how it was resampled, for the log. */
    public String description() { return description; }

    /**
     * @param timePoint 1-based time point
     * @param sizeLimit largest width, height and depth of the result
     */
    public static DisplayedVolume of(ImagePlus imp, int timePoint, int sizeLimit) {
        int nz = imp.getNSlices();
        int nt = imp.getNFrames();
        if (nz < 2) {
            throw new IllegalArgumentException("'" + imp.getTitle() + "' has a single Z plane: FPBioimage shows 3D volumes, so "
                + "open a Z stack" + (nt > 1 ? " (to view time as depth, use Image > Hyperstacks > Re-order Hyperstack to swap T and Z)" : "")
                + ".");
        }
        if (timePoint < 1 || timePoint > nt) {
            throw new IllegalArgumentException("Time point " + timePoint + " does not exist: '" + imp.getTitle() + "' has "
                + nt + " time point" + (nt == 1 ? "" : "s") + ".");
        }
        int w = imp.getWidth();
        int h = imp.getHeight();
        int[] channels = shownChannels(imp);
        int[][] tables = new int[channels.length][];
        double[] mins = new double[channels.length];
        double[] maxs = new double[channels.length];
        for (int k = 0; k < channels.length; k++) {
            LUT lut = lutOf(imp, channels[k]);
            tables[k] = colours(lut);
            mins[k] = lut == null ? imp.getDisplayRangeMin() : lut.min;
            maxs[k] = lut == null ? imp.getDisplayRangeMax() : lut.max;
        }
        int[] size = FpbExporter.fitToLimit(w, h, nz, sizeLimit);
        ImageStack stack = imp.getStack();
        int[][] slices = new int[nz][];
        for (int z = 1; z <= nz; z++) {
            int[] rgb = new int[w * h];
            for (int k = 0; k < channels.length; k++) {
                ImageProcessor ip = stack.getProcessor(imp.getStackIndex(channels[k], z, timePoint));
                addChannel(ip, tables[k], mins[k], maxs[k], rgb);
            }
            if (size[0] != w || size[1] != h) {
                ColorProcessor cp = new ColorProcessor(w, h, rgb);
                cp.setInterpolationMethod(ImageProcessor.BILINEAR);
                rgb = (int[]) cp.resize(size[0], size[1], true).getPixels();
            }
            for (int i = 0; i < rgb.length; i++) {
                rgb[i] |= 0xff000000;
            }
            slices[z - 1] = rgb;
        }
        RgbVolume v = new RgbVolume(size[0], size[1], slices).resampleDepth(size[2]);
        Calibration cal = imp.getCalibration();
        double[] voxel = {
            positive(cal.pixelWidth) * w / size[0],
            positive(cal.pixelHeight) * h / size[1],
            positive(cal.pixelDepth) * nz / size[2]};
        String desc = String.format(java.util.Locale.ROOT, "'%s': %d x %d x %d, time point %d of %d, channel%s %s -> %d x %d x %d, voxel %.4g x %.4g x %.4g %s",
            imp.getTitle(), w, h, nz, timePoint, nt, channels.length == 1 ? "" : "s", java.util.Arrays.toString(channels),
            size[0], size[1], size[2], voxel[0], voxel[1], voxel[2], cal.getUnit());
        return new DisplayedVolume(v, voxel, desc);
    }

    private static double positive(double v) {
        return v > 0 && !Double.isInfinite(v) ? v : 1.0;
    }

    /** 1-based channels that the display shows: the active ones of a composite, else the current one. */
    static int[] shownChannels(ImagePlus imp) {
        int nc = imp.getNChannels();
        if (imp.isComposite() && ((CompositeImage) imp).getMode() == CompositeImage.COMPOSITE) {
            boolean[] active = ((CompositeImage) imp).getActiveChannels();
            int count = 0;
            for (int c = 0; c < nc; c++) {
                if (active[c]) {
                    count++;
                }
            }
            if (count == 0) {
                throw new IllegalArgumentException("All channels of '" + imp.getTitle() + "' are switched off: "
                    + "turn on at least one in Image > Color > Channels Tool.");
            }
            int[] out = new int[count];
            for (int c = 0, k = 0; c < nc; c++) {
                if (active[c]) {
                    out[k++] = c + 1;
                }
            }
            return out;
        }
        return new int[] {Math.max(1, Math.min(nc, imp.getC()))};
    }

    private static LUT lutOf(ImagePlus imp, int channel) {
        if (imp.getType() == ImagePlus.COLOR_RGB) {
            return null;
        }
        if (imp.isComposite()) {
            CompositeImage ci = (CompositeImage) imp;
            if (ci.getMode() == CompositeImage.GRAYSCALE) {
                LUT src = ci.getChannelLut(channel);
                LUT gray = LUT.createLutFromColor(java.awt.Color.white);
                gray.min = src.min;
                gray.max = src.max;
                return gray;
            }
            return ci.getChannelLut(channel);
        }
        ImageProcessor ip = imp.getProcessor();
        LUT lut = ip.getLut();
        lut.min = ip.getMin();
        lut.max = ip.getMax();
        return lut;
    }

    private static int[] colours(LUT lut) {
        if (lut == null) {
            return null;
        }
        int[] t = new int[256];
        for (int i = 0; i < 256; i++) {
            t[i] = lut.getRGB(i) & 0xffffff;
        }
        return t;
    }

    private static void addChannel(ImageProcessor ip, int[] table, double min, double max, int[] rgb) {
        int n = rgb.length;
        Object px = ip.getPixels();
        if (table == null) {
            int[] p = (int[]) px;
            for (int i = 0; i < n; i++) {
                rgb[i] = addClipped(rgb[i], p[i] & 0xffffff);
            }
            return;
        }
        // ImageJ's own 8-bit display scaling: 256 bins over [min, max].
        if (px instanceof float[]) {
            float[] p = (float[]) px;
            double scale = 256.0 / Math.max(max - min, 1e-30);
            for (int i = 0; i < n; i++) {
                rgb[i] = addClipped(rgb[i], table[bin((p[i] - min) * scale)]);
            }
            return;
        }
        double scale = 256.0 / (max - min + 1);
        if (px instanceof byte[]) {
            int[] mapped = new int[256];
            for (int v = 0; v < 256; v++) {
                mapped[v] = table[bin((v - min) * scale)];
            }
            byte[] p = (byte[]) px;
            for (int i = 0; i < n; i++) {
                rgb[i] = addClipped(rgb[i], mapped[p[i] & 0xff]);
            }
        } else {
            short[] p = (short[]) px;
            for (int i = 0; i < n; i++) {
                rgb[i] = addClipped(rgb[i], table[bin(((p[i] & 0xffff) - min) * scale)]);
            }
        }
    }

    private static int bin(double s) {
        return s <= 0 || Double.isNaN(s) ? 0 : s >= 255 ? 255 : (int) s;
    }

    private static int addClipped(int a, int b) {
        int r = Math.min(255, ((a >> 16) & 0xff) + ((b >> 16) & 0xff));
        int g = Math.min(255, ((a >> 8) & 0xff) + ((b >> 8) & 0xff));
        int bl = Math.min(255, (a & 0xff) + (b & 0xff));
        return (r << 16) | (g << 8) | bl;
    }
}
