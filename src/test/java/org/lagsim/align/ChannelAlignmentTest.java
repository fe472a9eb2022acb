package org.lagsim.align;

import org.junit.jupiter.api.Test;
import org.lagsim.layout.CameraLayout;
import org.lagsim.layout.CameraSplit;
import org.lagsim.model.AngleParameters;
import org.lagsim.model.IlluminationParameters;
import org.lagsim.simulate.SimulationSettings;
import org.lagsim.testdata.MultiColour;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;

import static org.junit.jupiter.api.Assertions.*;

/**
 * The acceptance on simulated Optosplit frames (100X TIRF lens, 65 nm raw pixels, 256 px
 * per part, RL out with 5 steps as the thesis' bead protocol): beads seen through 525 and 676 nm
 * (and 600 nm) with known chromatic shifts of a few tenths to a few SIM px and a 0.3 % magnification.
 */
class ChannelAlignmentTest {
    static final double SIM_PX_NM = 32.5;
    static final int SIZE = 256;
    static final MultiColour.Colour GREEN = new MultiColour.Colour(525, 0, 0, 1);
    static final MultiColour.Colour RED = new MultiColour.Colour(676, 1.3, -0.4, 1.003);
    static final MultiColour.Colour ORANGE = new MultiColour.Colour(600, -0.15, 0.6, 1);
    static final CameraLayout GIVEN_GAP = CameraLayout.of(CameraSplit.OPTOSPLIT_2H, 8);

    private static AlignmentPipeline.Reconstructed beads2;
    // Measured 0.019 and 0.052 SIM px.
    static final double MEAN_BOUND = 0.03, MEDIAN_BOUND = 0.08;

    /** The 2-colour bead slide of seed 1, reconstructed once for several tests. */
    static synchronized AlignmentPipeline.Reconstructed beads() {
        if (beads2 == null) beads2 = AlignmentPipeline.reconstruct(
                MultiColour.simulate(CameraSplit.OPTOSPLIT_2H, 8, SIZE, SimulationSettings.Sample.BEADS, 1, GREEN, RED), GIVEN_GAP, 525, 676);
        return beads2;
    }

    /** Where channel c shows what the reference shows at the SIM point (x, y), minus (x, y): (m - 1)(X - C) + 2 d. */
    static double[] trueOffset(MultiColour.Colour c, double x, double y) {
        double centre = SIZE - 1;
        return new double[] {(c.magnification - 1) * (x - centre) + 2 * c.dx, (c.magnification - 1) * (y - centre) + 2 * c.dy};
    }

    /** Largest error of the measured offset over the field's centre and corners, SIM px. */
    static double worstOffsetError(ChannelTransform t, MultiColour.Colour c) {
        double worst = 0;
        int n = 2 * SIZE - 1;
        for (double[] p : new double[][] {{n / 2.0, n / 2.0}, {0, 0}, {n, 0}, {0, n}, {n, n}}) {
            double[] m = t.offsetAt(p[0], p[1], SIM_PX_NM), e = trueOffset(c, p[0], p[1]);
            worst = Math.max(worst, Math.hypot(m[0] - e[0], m[1] - e[1]));
        }
        return worst;
    }

    static ChannelAlignment alignment(AlignmentPipeline.Reconstructed r, List<ChannelTransform> t) {
        return new ChannelAlignment(0, t, SIM_PX_NM, r.result.width, r.result.height, "2026-12-15T00:00:00Z", "simulated beads",
                Collections.<String>emptyList(), CameraSplit.OPTOSPLIT_2H.label(), r.parts.regions());
    }

    @Test
    void twoColourShiftAndMagnificationAreRecoveredOverSeeds() {
        for (long seed = 1; seed <= 3; seed++) {
            AlignmentPipeline.Reconstructed r = seed == 1 ? beads() : AlignmentPipeline.reconstruct(
                    MultiColour.simulate(CameraSplit.OPTOSPLIT_2H, 8, SIZE, SimulationSettings.Sample.BEADS, seed, GREEN, RED), GIVEN_GAP, 525, 676);
            ChannelTransform t = AlignmentMeasurement.measure(r.channels(), r.result.width, r.result.height, SIM_PX_NM, 0, TransformModel.AUTO).get(1);
            double err = worstOffsetError(t, RED), magErr = Math.abs(t.magnification() - RED.magnification);
            System.out.printf("seed %d: %s; worst offset error %.4f SIM px, magnification error %.4f %%%n", seed,
                    t.describe(SIZE - 0.5, SIZE - 0.5, SIM_PX_NM), err, 100 * magErr);
            // The issue asks for 0.1 SIM px and 0.05 %; measured at most 0.051 px (a field corner) and 0.012 %.
            assertTrue(err < 0.075, "seed " + seed + ": offset error " + err + " SIM px");
            assertTrue(magErr < 0.0002, "seed " + seed + ": magnification error " + magErr);
            assertNotEquals(TransformModel.TRANSLATION, t.model(), "a 0.3 % magnification must not be fitted as a shift");
            assertTrue(t.rmsNm() < 5 && t.beads() >= 60, "RMS " + t.rmsNm() + " nm over " + t.beads() + " beads");
        }
    }

    @Test
    void threeColourFrameIsSplitEachPatternIsRightAndEveryChannelAligned() {
        MultiColour.Frame f = MultiColour.simulate(CameraSplit.OPTOSPLIT_3H, 8, SIZE, SimulationSettings.Sample.BEADS, 4, GREEN, RED, ORANGE);
        AlignmentPipeline.Reconstructed r = AlignmentPipeline.reconstruct(f, CameraLayout.of(CameraSplit.OPTOSPLIT_3H, 8), 525, 676, 600);
        for (int c = 0; c < 3; c++) {
            IlluminationParameters truth = f.channels.get(c).parameters(), est = r.result.estimates.get(c).parameters;
            for (int a = 0; a < 3; a++) {
                AngleParameters ta = truth.angle(a), ea = est.angle(a);
                double dk = Math.hypot(ta.kx() - ea.kx(), ta.ky() - ea.ky()), dkMinus = Math.hypot(ta.kx() + ea.kx(), ta.ky() + ea.ky());
                assertTrue(Math.min(dk, dkMinus) < 2e-4 * ta.kMagnitude() + 2e-5, "channel " + (c + 1) + " angle " + a + ": k error " + Math.min(dk, dkMinus));
            }
        }
        // Each channel has its own |k| (Table 2.1: 676 nm uses another SLM grating than 525 nm), and each was found.
        double k1 = r.result.estimates.get(0).parameters.angle(0).kMagnitude(), k2 = r.result.estimates.get(1).parameters.angle(0).kMagnitude();
        assertTrue(Math.abs(k1 - k2) > 0.01, "|k| " + k1 + " and " + k2);
        List<ChannelTransform> t = AlignmentMeasurement.measure(r.channels(), r.result.width, r.result.height, SIM_PX_NM, 0, TransformModel.AUTO);
        // Measured 0.071 (red, 0.3 % magnified) and 0.010 SIM px (orange): the 0.1.
        assertTrue(worstOffsetError(t.get(1), RED) < 0.1, "red: " + worstOffsetError(t.get(1), RED));
        assertTrue(worstOffsetError(t.get(2), ORANGE) < 0.03, "orange: " + worstOffsetError(t.get(2), ORANGE));
        System.out.printf("3 colours: red %.4f, orange %.4f SIM px worst offset error; orange %s%n", worstOffsetError(t.get(1), RED),
                worstOffsetError(t.get(2), ORANGE), t.get(2).describe(SIZE - 0.5, SIZE - 0.5, SIM_PX_NM));
    }

    @Test
    void applyingTheBeadAlignmentToAnotherSampleMakesItsChannelsCoincide() {
        AlignmentPipeline.Reconstructed b = beads();
        ChannelAlignment a = alignment(b, AlignmentMeasurement.measure(b.channels(), b.result.width, b.result.height, SIM_PX_NM, 0, TransformModel.AUTO));
        // Another sample (beads among filaments, with haze), its gap found in the data: the cut may differ from the bead slide's.
        MultiColour.Frame f = MultiColour.simulateWithBackground(CameraSplit.OPTOSPLIT_2H, 8, SIZE, SimulationSettings.Sample.MIXED, 9, 0.3, GREEN, RED);
        AlignmentPipeline.Reconstructed r = AlignmentPipeline.reconstruct(f, CameraLayout.of(CameraSplit.OPTOSPLIT_2H, CameraLayout.FIND_GAP), 525, 676);
        ChannelAlignment here = a.forRegions(r.parts.regions());
        int w = r.result.width, h = r.result.height;
        float[] green = r.result.frames[0], red = ChannelWarp.apply(r.result.frames[1], w, h, here.transform(1), SIM_PX_NM);
        double[] before = CrossCorrelation.peak(green, r.result.frames[1], w, h), after = CrossCorrelation.peak(green, red, w, h);
        System.out.printf("cross-correlation peak before (%.3f, %.3f), after (%.3f, %.3f) SIM px%n", before[0], before[1], after[0], after[1]);
        assertTrue(Math.hypot(before[0], before[1]) > 2, "the test needs a visible offset before: " + before[0] + ", " + before[1]);
        assertEquals(0, Math.round(after[0]), "peak at zero shift");
        assertEquals(0, Math.round(after[1]), "peak at zero shift");
        assertTrue(Math.hypot(after[0], after[1]) < 0.05, "sub-pixel peak " + after[0] + ", " + after[1]);
        // Bead centroids of the aligned channels: paired beads coincide.
        List<Bead> g = BeadDetector.detect(green, w, h), rd = BeadDetector.detect(red, w, h);
        List<int[]> pairs = BeadMatcher.pair(g, rd, x -> new double[] {x.x, x.y}, 1);
        double mx = 0, my = 0;
        double[] dist = new double[pairs.size()];
        for (int i = 0; i < dist.length; i++) {
            int[] p = pairs.get(i);
            double dx = rd.get(p[1]).x - g.get(p[0]).x, dy = rd.get(p[1]).y - g.get(p[0]).y;
            mx += dx / dist.length;
            my += dy / dist.length;
            dist[i] = Math.hypot(dx, dy);
        }
        java.util.Arrays.sort(dist);
        double median = dist[dist.length / 2];
        System.out.printf("after apply: %d bead pairs, mean displacement (%.4f, %.4f), median distance %.4f SIM px%n", pairs.size(), mx, my, median);
        assertTrue(pairs.size() >= 20, pairs.size() + " pairs");
        // Beads among filaments and haze: a few centroids are pulled by a crossing filament, so the typical (median) bead is the measure.
        assertTrue(Math.hypot(mx, my) < MEAN_BOUND && median < MEDIAN_BOUND, "the issue allows 0.15 SIM px");
    }

    @Test
    void measureApplyMeasureLeavesNoResidual() {
        AlignmentPipeline.Reconstructed b = beads();
        int w = b.result.width, h = b.result.height;
        List<ChannelTransform> t = AlignmentMeasurement.measure(b.channels(), w, h, SIM_PX_NM, 0, TransformModel.AUTO);
        float[][] aligned = {b.result.frames[0], ChannelWarp.apply(b.result.frames[1], w, h, t.get(1), SIM_PX_NM)};
        ChannelTransform again = AlignmentMeasurement.measure(aligned, w, h, SIM_PX_NM, 0, TransformModel.AFFINE).get(1);
        double worst = 0;
        for (double[] p : new double[][] {{w / 2.0, h / 2.0}, {20, 20}, {w - 20, 20}, {20, h - 20}, {w - 20, h - 20}}) {
            double[] o = again.offsetAt(p[0], p[1], SIM_PX_NM);
            worst = Math.max(worst, Math.hypot(o[0], o[1]));
        }
        System.out.printf("round trip: residual offset %.4f SIM px, %s%n", worst, again.describe(w / 2.0, h / 2.0, SIM_PX_NM));
        assertTrue(worst < 0.032, "round-trip residual " + worst + " SIM px (the issue allows 0.05)");
    }

    @Test
    void aShiftOnlyAlignmentIsAppliedWithoutInterpolation() {
        AlignmentPipeline.Reconstructed b = AlignmentPipeline.reconstruct(MultiColour.simulate(CameraSplit.OPTOSPLIT_2H, 8, SIZE,
                SimulationSettings.Sample.BEADS, 5, GREEN, new MultiColour.Colour(676, 0.35, 0.2, 1)), GIVEN_GAP, 525, 676);
        ChannelTransform t = AlignmentMeasurement.measure(b.channels(), b.result.width, b.result.height, SIM_PX_NM, 0, TransformModel.AUTO).get(1);
        assertEquals(TransformModel.TRANSLATION, t.model(), t.describe(0, 0, SIM_PX_NM));
        assertTrue(t.isTranslation());
        double[] o = t.offsetAt(100, 100, SIM_PX_NM);
        assertEquals(0.7, o[0], 0.03);
        assertEquals(0.4, o[1], 0.03);
        // Channel 2 as the reference: channel 1 then carries the inverse offset, and channel 2 the identity.
        List<ChannelTransform> byTwo = AlignmentMeasurement.measure(b.channels(), b.result.width, b.result.height, SIM_PX_NM, 1, TransformModel.AUTO);
        double[] inverse = byTwo.get(0).offsetAt(100, 100, SIM_PX_NM);
        assertEquals(-o[0], inverse[0], 0.01, "reference channel 2");
        assertEquals(-o[1], inverse[1], 0.01, "reference channel 2");
        assertEquals(0, Math.hypot(byTwo.get(1).offsetAt(100, 100, SIM_PX_NM)[0], byTwo.get(1).offsetAt(100, 100, SIM_PX_NM)[1]), 0);
        int w = b.result.width, h = b.result.height;
        float[][] aligned = {b.result.frames[0], ChannelWarp.apply(b.result.frames[1], w, h, t, SIM_PX_NM)};
        // The Fourier shift itself, not an interpolation that happens to put the centroids in place too.
        assertArrayEquals(ChannelWarp.shift(b.result.frames[1], w, h, t.txNm() / SIM_PX_NM, t.tyNm() / SIM_PX_NM), aligned[1]);
        double[] r = AlignmentMeasurement.measure(aligned, w, h, SIM_PX_NM, 0, TransformModel.TRANSLATION).get(1).offsetAt(100, 100, SIM_PX_NM);
        assertTrue(Math.hypot(r[0], r[1]) < 0.01, "after the Fourier shift: " + r[0] + ", " + r[1]);
    }

    @Test
    void aSingleChannelOrTooFewBeadsAreRefusedClearly() {
        float[] one = Spots.image(200, 200, Spots.grid(200, 200, 5, 0, 0), 1.3);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> AlignmentMeasurement.measure(new float[][] {one}, 200, 200, 30, 0, TransformModel.AUTO));
        assertTrue(e.getMessage().contains("one channel"), e.getMessage());
        List<double[]> two = new ArrayList<>();
        two.add(new double[] {50, 60});
        two.add(new double[] {140, 120});
        float[] a = Spots.image(200, 200, two, 1.3), b = Spots.image(200, 200, Spots.shifted(two, 0.4, 0.2), 1.3);
        e = assertThrows(IllegalArgumentException.class, () -> AlignmentMeasurement.measure(new float[][] {a, b}, 200, 200, 30, 0, TransformModel.AUTO));
        assertTrue(e.getMessage().contains("2 isolated bead(s)") && e.getMessage().contains("at least 3"), e.getMessage());
        List<double[]> five = Spots.grid(200, 200, 5, 0, 0).subList(0, 5);
        float[] c = Spots.image(200, 200, five, 1.3), d = Spots.image(200, 200, Spots.shifted(five, 0.4, 0.2), 1.3);
        e = assertThrows(IllegalArgumentException.class, () -> AlignmentMeasurement.measure(new float[][] {c, d}, 200, 200, 30, 0, TransformModel.AFFINE));
        assertTrue(e.getMessage().contains("affine needs at least 6"), e.getMessage());
        // The same five beads are enough for a translation.
        ChannelTransform t = AlignmentMeasurement.measure(new float[][] {c, d}, 200, 200, 30, 0, TransformModel.AUTO).get(1);
        assertEquals(0.4, t.offsetAt(0, 0, 30)[0], 0.01);
    }

    @Test
    void alignmentFileRoundTripsAndFollowsAnotherCut() {
        AlignmentPipeline.Reconstructed b = beads();
        ChannelAlignment a = alignment(b, AlignmentMeasurement.measure(b.channels(), b.result.width, b.result.height, SIM_PX_NM, 0, TransformModel.AUTO));
        ChannelAlignment back = AlignmentJson.fromJson(AlignmentJson.toJson(a));
        assertEquals(a.reference(), back.reference());
        assertEquals(a.regions(), back.regions());
        assertArrayEquals(a.transform(1).matrix(), back.transform(1).matrix(), 0);
        assertEquals(a.transform(1).txNm(), back.transform(1).txNm(), 0);
        assertEquals(a.transform(1).beads(), back.transform(1).beads());
        // Cut 3 raw px further left in channel 2: the channel then sees everything 6 SIM px further right.
        List<org.lagsim.layout.Region> moved = new ArrayList<>(a.regions());
        org.lagsim.layout.Region r1 = moved.get(1);
        moved.set(1, new org.lagsim.layout.Region(r1.x - 3, r1.y, r1.width, r1.height));
        double[] o = a.transform(1).offsetAt(100, 100, SIM_PX_NM), o2 = a.forRegions(moved).transform(1).offsetAt(100, 100, SIM_PX_NM);
        assertEquals(o[0] + 6, o2[0], 1e-9);
        assertEquals(o[1], o2[1], 1e-9);
        assertThrows(IllegalArgumentException.class, () -> AlignmentJson.fromJson("{\"format\": \"something else\"}"));
    }

    /**
     * The camera regions are in camera pixels: on an alignment measured on a widefield image (one
     * image pixel per camera pixel) a cut 3 px further left moves the offset by 3 px, on a SIM
     * reconstruction by 6 SIM px; both are 195 nm at 65 nm camera pixels.
     */
    @Test
    void anotherCutMovesTheOffsetByTheCameraPixelsAtTheBeadImagesSampling() {
        List<org.lagsim.layout.Region> cut = java.util.Arrays.asList(new org.lagsim.layout.Region(0, 0, 200, 180),
                new org.lagsim.layout.Region(208, 0, 200, 180));
        List<org.lagsim.layout.Region> moved = java.util.Arrays.asList(cut.get(0), new org.lagsim.layout.Region(205, 0, 200, 180));
        ChannelTransform red = new ChannelTransform(TransformModel.SIMILARITY, new double[] {1.003, 0.0004, -0.0004, 1.003}, 84, -26, 1.2, 0,
                Collections.<double[]>emptyList());
        for (int sampling = 1; sampling <= 2; sampling++) {
            double px = 65.0 / sampling;
            ChannelAlignment a = new ChannelAlignment(0, java.util.Arrays.asList(ChannelTransform.identity(), red), px, 200 * sampling, 180 * sampling,
                    "", "", Collections.<String>emptyList(), CameraSplit.OPTOSPLIT_2H.label(), cut);
            double[] o = a.transform(1).toReference(50, 60, px), o2 = a.forRegions(moved).transform(1).toReference(50 + 3 * sampling, 60, px);
            // The same bead, seen 3 camera px further right in the new cut, lands where it landed before.
            assertEquals(o[0], o2[0], 1e-9, "sampling " + sampling);
            assertEquals(o[1], o2[1], 1e-9, "sampling " + sampling);
        }
        ChannelAlignment cropped = new ChannelAlignment(0, java.util.Arrays.asList(ChannelTransform.identity(), red), 32.5, 300, 360, "", "",
                Collections.<String>emptyList(), CameraSplit.OPTOSPLIT_2H.label(), cut);
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> cropped.forRegions(moved));
        assertTrue(e.getMessage().contains("no whole multiple of its camera part"), e.getMessage());
    }

}
