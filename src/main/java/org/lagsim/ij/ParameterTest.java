package org.lagsim.ij;

import ij.ImagePlus;
import org.lagsim.batch.ReconstructionRequest;
import org.lagsim.batch.StackReconstruction;
import org.lagsim.layout.RawLayout;
import org.lagsim.model.SimFrame;
import org.lagsim.recon.ReconstructionPlan;

import java.awt.Rectangle;
import java.lang.ref.SoftReference;
import java.util.Arrays;

/**
 * One test of the Parameter chooser, without its window: reconstructs SIM frame (c, z, t) of an
 * image, or a region of it, with the pattern estimated on that frame itself (so a region test
 * needs no other data). Tests usually differ only in their filter settings, so the estimate of the
 * last tested frame is kept, and so is its plan, whose costliest table survives a change of the
 * Wiener parameter or apodisation: a repeated test costs little more than one frame. The estimate
 * is kept only while the frame's pixels, the region, the optics and the estimation settings stay
 * the same.
 */
public final class ParameterTest {
    /** The reconstructed test frame at 2x sampling and the estimate it used. */
    public static final class Outcome {
        public final float[] pixels;
        public final int width, height;
        public final StackReconstruction.ChannelEstimate estimate;
        /** True when the estimate was kept from the previous test rather than made anew. */
        public final boolean keptEstimate;

        Outcome(float[] pixels, int width, int height, StackReconstruction.ChannelEstimate estimate, boolean keptEstimate) {
            this.pixels = pixels;
            this.width = width;
            this.height = height;
            this.estimate = estimate;
            this.keptEstimate = keptEstimate;
        }
    }

    /** The last test's frame (as a key), its estimate and, while memory allows, its plan. */
    private static final class Kept {
        final String key;
        final StackReconstruction.ChannelEstimate estimate;
        final SoftReference<ReconstructionPlan> plan;

        Kept(String key, StackReconstruction.ChannelEstimate estimate, ReconstructionPlan plan) {
            this.key = key;
            this.estimate = estimate;
            this.plan = new SoftReference<>(plan);
        }
    }

    private static Kept last;

    private ParameterTest() {}

    /**
     * @param c 1-based channel, z slice and t time point of the SIM frame
     * @param roi region to test, or null for the whole field
     * @throws IllegalArgumentException when the frame does not exist or the pattern is not found
     */
    public static Outcome run(ImagePlus imp, LagSimSettings s, int c, int z, int t, Rectangle roi) {
        SimImages src = SimImages.of(imp, s.rawOrder, roi, s.cameraLayout());
        RawLayout l = src.layout();
        if (c < 1 || c > l.channels() || z < 1 || z > l.slices() || t < 1 || t > l.frames())
            throw new IllegalArgumentException(String.format("SIM frame c%d z%d t%d does not exist: the image has %d channel(s), %d slice(s), %d time point(s) of SIM frames",
                    c, z, t, l.channels(), l.slices(), l.frames()));
        LagSimSettings here = s.copy();
        here.estimationSlice = z;
        here.estimationFrame = t;
        ReconstructionRequest req = here.request(l.channels(), false, org.lagsim.batch.Sectioning.OFF);
        SimFrame frame = src.frame(c - 1, z - 1, t - 1);
        String key = key(imp, src, req, c, z, t, frame);
        Kept kept;
        synchronized (ParameterTest.class) {
            kept = last != null && last.key.equals(key) ? last : null;
        }
        StackReconstruction.ChannelEstimate e;
        ReconstructionPlan plan = null;
        if (kept != null) {
            e = kept.estimate.withFilters(s.filters);
            ReconstructionPlan p = kept.plan.get();
            if (p != null) plan = p.withFilters(s.filters);
        } else {
            e = StackReconstruction.estimate(l, src, req, c - 1);
        }
        if (plan == null) plan = ReconstructionPlan.create(src.width(), src.height(), req.optics(c - 1), e.parameters, e.filters);
        synchronized (ParameterTest.class) {
            last = new Kept(key, e, plan);
        }
        float[] px = plan.reconstruct(frame, e.background);
        return new Outcome(px, 2 * src.width(), 2 * src.height(), e, kept != null);
    }

    /** What the estimate depends on: the image and its pixels there, the frame, region, optics and estimation settings. */
    private static String key(ImagePlus imp, SimImages src, ReconstructionRequest req, int c, int z, int t, SimFrame frame) {
        int hash = 1;
        for (int i = 0; i < frame.nPlanes(); i++) hash = 31 * hash + Arrays.hashCode(frame.plane(i));
        return imp.getID() + " " + src.crop() + " " + src.layout() + " c" + c + " z" + z + " t" + t + " " + req.optics(c - 1)
                + " " + req.lens().label() + " " + req.mode().label() + " " + req.estimationSettings(c - 1)
                + " background " + (req.estimateBackground() ? "estimated" : req.background()) + " pixels " + hash;
    }
}
