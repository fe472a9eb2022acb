package org.lagsim.ij;

import ij.ImagePlus;
import ij.ImageStack;
import ij.gui.Roi;
import ij.process.ImageProcessor;
import org.lagsim.batch.StackReconstruction;
import org.lagsim.layout.CameraLayout;
import org.lagsim.layout.Region;
import org.lagsim.layout.RawLayout;
import org.lagsim.layout.RawOrder;
import org.lagsim.layout.RawOrderDetector;
import org.lagsim.model.FrameCheck;
import org.lagsim.model.SimFrame;

import java.awt.Rectangle;

/**
 * Reads SIM frames out of a raw ImagePlus: works out the layout from its hyperstack dimensions
 * (detecting the raw order when asked), cuts each camera frame into its parts when it holds an
 * Optosplit's channels side by side, and converts the 9 planes of each (channel, slice, frame) to
 * float, optionally cropped to a rectangle (taken within the part that holds it, in every part).
 */
public final class SimImages implements StackReconstruction.FrameSource {
    private final ImagePlus imp;
    private final RawLayout layout;
    private final Rectangle crop;
    private final RawOrderDetector.Result detected;
    private final CameraLayout.Parts parts;
    /** Per camera part, the pixels read (part region intersected with the crop), in frame coordinates. */
    private final Rectangle[] reads;

    private SimImages(ImagePlus imp, RawLayout layout, Rectangle crop, RawOrderDetector.Result detected, CameraLayout.Parts parts) {
        this.imp = imp;
        this.layout = layout;
        this.crop = crop;
        this.detected = detected;
        this.parts = parts;
        reads = new Rectangle[parts.regions().size()];
        Region first = parts.region(0);
        Rectangle within = crop.intersection(new Rectangle(first.x, first.y, first.width, first.height));
        for (Region r : parts.regions())
            if (crop.intersects(new Rectangle(r.x, r.y, r.width, r.height))) {
                within = crop.intersection(new Rectangle(r.x, r.y, r.width, r.height));
                within.translate(-r.x, -r.y);
                break;
            }
        for (int i = 0; i < reads.length; i++) {
            Region r = parts.region(i);
            reads[i] = new Rectangle(r.x + within.x, r.y + within.y, within.width, within.height);
        }
    }

    /**
     * @param crop region to read, or null for the whole field
     * @throws IllegalArgumentException for RGB images or plane counts that are not whole SIM frames
     */
    public static SimImages of(ImagePlus imp, RawOrder order, Rectangle crop) {
        return of(imp, order, crop, CameraLayout.SINGLE);
    }

    /**
     * @param camera how each camera frame holds the channels (finding the Optosplit gap on the first SIM frame's widefield)
     */
    public static SimImages of(ImagePlus imp, RawOrder order, Rectangle crop, CameraLayout camera) {
        if (imp.getBitDepth() == 24)
            throw new IllegalArgumentException("'" + imp.getTitle() + "' is an RGB image; raw SIM data are 8-, 16- or 32-bit grey: "
                    + "open the camera's original TIFF (or Image > Type > 16-bit)");
        int[] d = imp.getDimensions();
        RawLayout layout = RawLayout.of(d[2], d[3], d[4], order == RawOrder.DETECT ? RawOrder.PHASES_FASTEST : order).withParts(camera.parts());
        Rectangle full = new Rectangle(0, 0, imp.getWidth(), imp.getHeight());
        Rectangle r = crop == null ? full : crop.intersection(full);
        float[] widefield = null;
        if (camera.findsGap()) {
            widefield = new float[imp.getWidth() * imp.getHeight()];
            for (int k = 0; k < layout.planesPerFrame(); k++) {
                float[] p = plane(imp, layout.stackIndexInFileOrder(0, 0, 0, k), full, null);
                for (int i = 0; i < p.length; i++) widefield[i] += p[i];
            }
        }
        SimImages s = new SimImages(imp, layout, r, null, camera.cut(imp.getWidth(), imp.getHeight(), widefield));
        if (order != RawOrder.DETECT) return s;
        float[][] planes = new float[layout.planesPerFrame()][];
        for (int k = 0; k < planes.length; k++) planes[k] = plane(imp, layout.stackIndexInFileOrder(0, 0, 0, k), s.reads[0], null);
        RawOrderDetector.Result det = RawOrderDetector.detect(planes, layout.nAngles(), layout.nPhases());
        return new SimImages(imp, layout.withOrder(det.order()), r, det, s.parts);
    }

    /** The image's rectangular selection, or null when it has none. */
    public static Rectangle roiBounds(ImagePlus imp) {
        Roi roi = imp.getRoi();
        return roi == null || !roi.isArea() ? null : roi.getBounds();
    }

    public RawLayout layout() { return layout; }
    /** Width of one channel's field (a camera part, cropped). */
    public int width() { return reads[0].width; }
    public int height() { return reads[0].height; }
    public Rectangle crop() { return crop; }
    /** The camera parts each frame was cut into (one whole-frame region without a split). */
    public CameraLayout.Parts parts() { return parts; }

    /** The detection outcome when the order was detected, else null. */
    public RawOrderDetector.Result detected() { return detected; }

    /** The plane as float, cropped; reads the pixel arrays directly (no per-pixel calls: a 512 px frame is 2.4 million pixels). */
    private static float[] plane(ImagePlus imp, int stackIndex, Rectangle read, float[] reuse) {
        ImageStack st = imp.getStack();
        ImageProcessor ip = st.getProcessor(stackIndex);
        int w = read.width, h = read.height, iw = ip.getWidth();
        float[] out = reuse != null && reuse.length == w * h ? reuse : new float[w * h];
        Object px = ip.getPixels();
        for (int y = 0; y < h; y++) {
            int s = (read.y + y) * iw + read.x, d = y * w;
            if (px instanceof float[]) System.arraycopy(px, s, out, d, w);
            else if (px instanceof short[]) {
                short[] p = (short[]) px;
                for (int x = 0; x < w; x++) out[d + x] = p[s + x] & 0xffff;
            } else if (px instanceof byte[]) {
                byte[] p = (byte[]) px;
                for (int x = 0; x < w; x++) out[d + x] = p[s + x] & 0xff;
            } else {
                for (int x = 0; x < w; x++) out[d + x] = ip.getf(s + x);
            }
        }
        return out;
    }

    /** 8- and 16-bit ImageJ images hold unsigned camera counts. */
    @Override
    public double saturation() { return FrameCheck.saturationOf(imp.getBitDepth()); }

    @Override
    public SimFrame frame(int c, int z, int t) { return frame(c, z, t, null); }

    /** The frame's planes are always copies (never the image's own arrays), so a finished frame can take the next one's pixels. */
    @Override
    public SimFrame frame(int c, int z, int t, SimFrame reuse) {
        int n = layout.planesPerFrame();
        boolean fits = reuse != null && reuse.nPlanes() == n;
        float[][] planes = new float[n][];
        for (int a = 0; a < layout.nAngles(); a++)
            for (int p = 0; p < layout.nPhases(); p++) {
                int k = a * layout.nPhases() + p;
                planes[k] = plane(imp, layout.stackIndex(c, z, t, a, p), reads[layout.part(c)], fits ? reuse.plane(k) : null);
            }
        return SimFrame.of(width(), height(), layout.nAngles(), layout.nPhases(), planes);
    }
}
