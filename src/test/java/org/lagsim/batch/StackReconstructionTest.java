package org.lagsim.batch;

import org.junit.jupiter.api.Test;
import org.lagsim.layout.RawLayout;
import org.lagsim.layout.RawOrder;
import org.lagsim.model.SimFrame;
import org.lagsim.optics.Lens;
import org.lagsim.optics.Optics;
import org.lagsim.optics.SlmMode;
import org.lagsim.recon.FilterSettings;
import org.lagsim.simulate.SimulatedStack;
import org.lagsim.simulate.SimulationSettings;
import org.lagsim.simulate.Simulator;

import java.util.Collections;
import java.util.concurrent.atomic.AtomicInteger;

import static org.junit.jupiter.api.Assertions.*;

class StackReconstructionTest {
    /** 1 channel x 3 slices x 2 frames; slice 2 in focus, slices 1 and 3 buried in haze. */
    private static final SimFrame[][] FRAMES = new SimFrame[3][2];
    private static final Optics OPTICS = Lens.TIRF_100X.optics(525);

    static {
        for (int z = 0; z < 3; z++) {
            SimulationSettings.Builder b = SimulationSettings.preset("tirf100x").size(128).kFractionOfCutoff(0.78).frames(2).seed(3);
            if (z != 1) b.outOfFocus(2.0);
            SimulatedStack s = Simulator.simulate(b.build());
            for (int t = 0; t < 2; t++) FRAMES[z][t] = s.frame(t);
        }
    }

    private static final RawLayout LAYOUT = RawLayout.of(1, 27, 2, RawOrder.PHASES_FASTEST);

    private static ReconstructionRequest request(int slice, int frame) {
        return new ReconstructionRequest(Collections.singletonList(OPTICS), Lens.TIRF_100X, SlmMode.SIM, FilterSettings.DEFAULT,
                false, slice, frame, -1, 2);
    }

    @Test
    void estimatesOnTheSharpestSliceOfTheFirstFrameByDefault() {
        StackReconstruction.ChannelEstimate e = StackReconstruction.estimate(LAYOUT, (c, z, t) -> FRAMES[z][t], request(0, 0), 0);
        assertEquals(1, e.slice);
        assertEquals(0, e.frame);
        assertTrue(e.report.warnings().isEmpty(), e.report.text());
        StackReconstruction.ChannelEstimate asked = StackReconstruction.estimate(LAYOUT, (c, z, t) -> FRAMES[z][t], request(3, 2), 0);
        assertEquals(2, asked.slice);
        assertEquals(1, asked.frame);
        IllegalArgumentException beyond = assertThrows(IllegalArgumentException.class,
                () -> StackReconstruction.estimate(LAYOUT, (c, z, t) -> FRAMES[z][t], request(4, 0), 0));
        assertTrue(beyond.getMessage().contains("estimation slice 4 is beyond the 3 slice(s)"), beyond.getMessage());
    }

    @Test
    void attenuationWithAPatternBeyondTheCutoffIsWarnedInTheEstimateAndTheRunsWarnings() {
        SimFrame tirf = Simulator.simulate(SimulationSettings.preset("tirf100x").size(96).seed(4).build()).frame(0);
        RawLayout one = RawLayout.of(1, 9, 1, RawOrder.PHASES_FASTEST);
        FilterSettings att = FilterSettings.builder().attenuation(true).build();
        ReconstructionRequest req = new ReconstructionRequest(Collections.singletonList(OPTICS), Lens.TIRF_100X, SlmMode.TIRF_SIM, att,
                false, 0, 0, -1, 1);
        StackReconstruction.Result r = StackReconstruction.run(one, (c, z, t) -> tirf, req, StackReconstruction.QualityGate.ALWAYS,
                ProgressListener.SILENT, Cancellation.NEVER);
        StackReconstruction.ChannelEstimate e = r.estimates.get(0);
        assertTrue(e.warnings().stream().anyMatch(w -> w.startsWith("channel 1: OTF attenuation with the pattern at")), e.text());
        assertTrue(e.text().contains("WARNING: channel 1: OTF attenuation"), e.text());
        assertTrue(r.warnings().containsAll(e.warnings()), "the run's warnings (Fiji log, batch log) include it: " + r.warnings());
        assertTrue(e.withFilters(FilterSettings.DEFAULT).warnings().stream().noneMatch(w -> w.contains("OTF attenuation")),
                "without attenuation there is nothing to warn about");
    }

    @Test
    void reconstructsEveryFrameWithProgressToTheEnd() {
        double[] last = {0, Double.NaN};
        AtomicInteger events = new AtomicInteger();
        StackReconstruction.Result r = StackReconstruction.run(LAYOUT, (c, z, t) -> FRAMES[z][t], request(0, 0), StackReconstruction.QualityGate.ALWAYS,
                new ProgressListener() {
                    @Override public synchronized void progress(double f, double eta, String s) { last[0] = f; last[1] = eta; events.incrementAndGet(); }
                    @Override public void log(String line) {}
                }, Cancellation.NEVER);
        assertEquals(6, r.frames.length);
        for (float[] f : r.frames) assertEquals(256 * 256, f.length);
        assertEquals(1.0, last[0], 1e-12);
        assertEquals(0.0, last[1], 1e-9);
        assertTrue(events.get() >= 6);
    }

    @Test
    void aNanPixelInAFrameOtherThanTheEstimationFrameStopsTheRunNamingIt() {
        SimFrame bad = copy(FRAMES[2][1]);
        bad.plane(4)[333] = Float.NaN;
        StackReconstruction.FrameSource src = (c, z, t) -> z == 2 && t == 1 ? bad : FRAMES[z][t];
        int[] written = {0};
        org.lagsim.model.InvalidDataException e = assertThrows(org.lagsim.model.InvalidDataException.class, () -> StackReconstruction.run(LAYOUT, src,
                request(0, 0), StackReconstruction.QualityGate.ALWAYS, (c, z, t, image) -> written[0]++, ProgressListener.SILENT, Cancellation.NEVER));
        // slice 3 of frame 2 is raw stack plane 27 x 1 + 18 + 5 = 50 (1-based)
        assertTrue(e.getMessage().startsWith("channel 1, slice 3, frame 2, plane 5 (angle 2, phase 2; stack plane 50) has 1 NaN"), e.getMessage());
        // Frames are read ahead of the sink, so fewer than the 5 good ones may have been handed on; never the bad one.
        assertTrue(written[0] < 6, written[0] + " frames handed on");
    }

    @Test
    void streamedResultsArriveInOrderEqualToTheInMemoryRunWithFewFramesInFlight() throws Exception {
        StackReconstruction.Result mem = StackReconstruction.run(LAYOUT, (c, z, t) -> FRAMES[z][t], request(2, 1), StackReconstruction.QualityGate.ALWAYS,
                ProgressListener.SILENT, Cancellation.NEVER);
        AtomicInteger read = new AtomicInteger(), maxAhead = new AtomicInteger();
        java.util.List<float[]> got = new java.util.ArrayList<>();
        java.util.List<Integer> order = new java.util.ArrayList<>();
        StackReconstruction.FrameSource counting = (c, z, t) -> {
            read.incrementAndGet();
            return FRAMES[z][t];
        };
        StackReconstruction.Summary s = StackReconstruction.run(LAYOUT, counting, request(2, 1), StackReconstruction.QualityGate.ALWAYS,
                (c, z, t, image) -> {
                    order.add(LAYOUT.resultIndex(c, z, t));
                    got.add(image);
                    maxAhead.accumulateAndGet(read.get() - got.size(), Math::max);
                }, ProgressListener.SILENT, Cancellation.NEVER);
        assertEquals(java.util.Arrays.asList(0, 1, 2, 3, 4, 5), order);
        for (int i = 0; i < 6; i++) assertArrayEquals(mem.frames[i], got.get(i), "frame " + i);
        assertEquals(mem.estimates.get(0).parameters.toString(), s.estimates.get(0).parameters.toString());
        // 2 threads: at most 2 per thread in flight, plus the estimation's own reads
        assertTrue(maxAhead.get() <= 2 * 2 + 2, "frames read ahead of the sink: " + maxAhead.get());
    }

    @Test
    void negativeAndSaturatedDataAreReportedOncePerKindWithTheirFrameCount() {
        StackReconstruction.FrameSource src = new StackReconstruction.FrameSource() {
            @Override public SimFrame frame(int c, int z, int t) {
                SimFrame f = copy(FRAMES[z][t]);
                f.plane(0)[0] = -3;
                return f;
            }

            @Override public double saturation() { return 1e9; }
        };
        java.util.List<String> log = new java.util.ArrayList<>();
        StackReconstruction.Result r = StackReconstruction.run(LAYOUT, src, request(2, 1), StackReconstruction.QualityGate.ALWAYS, new ProgressListener() {
            @Override public void progress(double f, double eta, String st) {}
            @Override public synchronized void log(String line) { log.add(line); }
        }, Cancellation.NEVER);
        long warned = log.stream().filter(l -> l.contains("has negative values")).count();
        assertEquals(1, warned, log.toString());
        assertTrue(r.warnings().stream().anyMatch(w -> w.contains("negative values in 6 of 6 frame(s)")), r.warnings().toString());
        for (float[] f : r.frames) for (float v : f) assertTrue(Float.isFinite(v));
    }

    private static SimFrame copy(SimFrame f) {
        float[][] p = new float[f.nPlanes()][];
        for (int k = 0; k < p.length; k++) p[k] = f.plane(k).clone();
        return SimFrame.of(f.width(), f.height(), p);
    }

    @Test
    void cancellingStopsTheRunAndAGateCanRefuse() {
        AtomicInteger polls = new AtomicInteger();
        Cancellation afterTwo = () -> polls.incrementAndGet() > 2;
        assertThrows(Cancellation.CancelledException.class, () -> StackReconstruction.run(LAYOUT, (c, z, t) -> FRAMES[z][t], request(0, 0),
                StackReconstruction.QualityGate.ALWAYS, ProgressListener.SILENT, afterTwo));
        assertThrows(Cancellation.CancelledException.class, () -> StackReconstruction.run(LAYOUT, (c, z, t) -> FRAMES[z][t], request(0, 0),
                report -> false, ProgressListener.SILENT, Cancellation.NEVER));
    }
}
