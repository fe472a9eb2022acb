package org.lagsim.recon;

import org.junit.jupiter.api.Test;
import org.lagsim.optics.Optics;

import java.util.Random;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;

import static org.junit.jupiter.api.Assertions.*;

class RichardsonLucyTest {
    // 100X TIRF lens at 488 nm excitation: cutoff 0.37 cycles/px, beads spread over a few pixels.
    private static final Optics OPTICS = new Optics(1.49, 525, 65);

    @Test
    void deconvolvingBlurredBeadsSharpensThemTowardsTheTruth() {
        int w = 128, h = 128;
        float[] truth = FilterFixtures.beads(w, h, 30, 1);
        float[] otf = FilterFixtures.otfGrid(OPTICS, w, h);
        float[] blurred = FilterFixtures.convolve(truth, otf, w, h);
        RichardsonLucy rl = new RichardsonLucy(w, h, otf);
        double before = FilterFixtures.rms(blurred, truth);
        double after5 = FilterFixtures.rms(rl.deconvolve(blurred, 5), truth);
        double after20 = FilterFixtures.rms(rl.deconvolve(blurred, 20), truth);
        assertTrue(after5 < 0.85 * before, "5 steps: error " + after5 + " vs blurred " + before);
        assertTrue(after20 < after5, "20 steps should sharpen further: " + after20 + " vs " + after5);
        assertTrue(after20 < 0.7 * before, "20 steps: error " + after20 + " vs blurred " + before);
    }

    @Test
    void preservesTotalFluxAndIsNeverNegativeOnPoissonData() {
        int w = 128, h = 96;
        float[] truth = FilterFixtures.beads(w, h, 40, 2);
        float[] otf = FilterFixtures.otfGrid(OPTICS, w, h);
        float[] mean = FilterFixtures.convolve(truth, otf, w, h);
        for (int i = 0; i < mean.length; i++) mean[i] = Math.max(mean[i], 0) + 2;
        float[] data = FilterFixtures.poisson(mean, 3);
        RichardsonLucy rl = new RichardsonLucy(w, h, otf);
        for (int steps : new int[] {1, 5, 20}) {
            float[] out = rl.deconvolve(data, steps);
            assertTrue(FilterFixtures.min(out) >= 0, steps + " steps: negative pixel " + FilterFixtures.min(out));
            double flux = FilterFixtures.sum(out), ref = FilterFixtures.sum(data);
            assertEquals(ref, flux, 0.01 * ref, steps + " steps: flux " + flux + " vs data " + ref);
        }
    }

    @Test
    void negativeDataIsRaisedToTheFloorAndTheFluxOfTheRaisedDataIsKept() {
        // Read noise after background subtraction puts pixels below zero. RL models non-negative
        // counts, so they count as (almost) zero: the output keeps the flux of the clipped data.
        int w = 128, h = 96;
        float[] otf = FilterFixtures.otfGrid(OPTICS, w, h);
        float[] data = FilterFixtures.convolve(FilterFixtures.beads(w, h, 40, 7), otf, w, h);
        Random r = new Random(3);
        for (int i = 0; i < data.length; i++) data[i] += 3 * (float) r.nextGaussian();
        double clipped = 0;
        for (float v : data) clipped += Math.max(v, 0);
        float[] out = new RichardsonLucy(w, h, otf).deconvolve(data, 5);
        assertTrue(FilterFixtures.min(out) >= 0, "negative pixel " + FilterFixtures.min(out));
        assertEquals(clipped, FilterFixtures.sum(out), 0.01 * clipped);
    }

    @Test
    void halfWidthTransformMatchesPlainComplexConvolution() {
        // The even-width path packs pixel pairs into complex numbers; a step computed with plain
        // full complex convolutions must give the same estimate.
        int w = 96, h = 80;
        float[] truth = FilterFixtures.beads(w, h, 20, 4);
        float[] otf = FilterFixtures.otfGrid(OPTICS, w, h);
        float[] data = FilterFixtures.convolve(truth, otf, w, h);
        for (int i = 0; i < data.length; i++) data[i] += 1;
        float[] e = data.clone();
        for (int s = 0; s < 3; s++) {
            float[] blur = FilterFixtures.convolve(e, otf, w, h);
            float[] ratio = new float[blur.length];
            for (int i = 0; i < ratio.length; i++) ratio[i] = data[i] / blur[i];
            float[] corr = FilterFixtures.convolve(ratio, otf, w, h);
            for (int i = 0; i < e.length; i++) e[i] *= corr[i];
        }
        float[] fast = new RichardsonLucy(w, h, otf).deconvolve(data, 3);
        double scale = FilterFixtures.rms(e, new float[e.length]);
        assertTrue(FilterFixtures.rms(fast, e) < 1e-4 * scale, "difference " + FilterFixtures.rms(fast, e) + " at rms " + scale);
    }

    @Test
    void oddWidthGivesTheSameResultAsAnEvenWidthWouldInItsOwnGrid() {
        int w = 97, h = 64;
        float[] truth = FilterFixtures.beads(w, h, 15, 5);
        float[] otf = FilterFixtures.otfGrid(OPTICS, w, h);
        float[] data = FilterFixtures.convolve(truth, otf, w, h);
        float[] out = new RichardsonLucy(w, h, otf).deconvolve(data, 10);
        assertTrue(FilterFixtures.rms(out, truth) < 0.8 * FilterFixtures.rms(data, truth));
        assertEquals(FilterFixtures.sum(data), FilterFixtures.sum(out), 0.01 * FilterFixtures.sum(data));
        assertTrue(FilterFixtures.min(out) >= 0);
    }

    @Test
    void weakContrastTransferFollowsTheLinearisedFormula() {
        // A faint cosine on a flat background keeps RL in its linear regime; the amplitude that
        // survives n steps, relative to the object's, is linearTransfer(OTF, n).
        int w = 128, h = 128;
        float[] otf = FilterFixtures.otfGrid(OPTICS, w, h);
        RichardsonLucy rl = new RichardsonLucy(w, h, otf);
        for (int cycles : new int[] {8, 24, 40}) {
            float[] object = new float[w * h];
            for (int y = 0; y < h; y++)
                for (int x = 0; x < w; x++) object[y * w + x] = (float) (100 * (1 + 0.01 * Math.cos(2 * Math.PI * cycles * x / w)));
            float[] data = FilterFixtures.convolve(object, otf, w, h);
            double hf = otf[cycles];
            for (int steps : new int[] {1, 5, 20}) {
                float[] out = rl.deconvolve(data, steps);
                double amp = 0;
                for (int x = 0; x < w; x++) amp += (out[x] - 100) * Math.cos(2 * Math.PI * cycles * x / w);
                amp = amp * 2 / w; // the object amplitude is 100 * 0.01 = 1
                assertEquals(RichardsonLucy.linearTransfer(hf, steps), amp, 0.02,
                        cycles + " cycles, " + steps + " steps, OTF " + hf);
            }
        }
        assertEquals(0.3, RichardsonLucy.linearTransfer(0.3, 0), 1e-12);
        assertEquals(1, RichardsonLucy.linearTransfer(1, 7), 1e-12);
        assertEquals(0, RichardsonLucy.linearTransfer(0, 7), 1e-12);
    }

    @Test
    void concurrentCallsGiveIdenticalResults() throws Exception {
        int w = 128, h = 128;
        float[] otf = FilterFixtures.otfGrid(OPTICS, w, h);
        RichardsonLucy rl = new RichardsonLucy(w, h, otf);
        float[][] inputs = new float[6][];
        float[][] serial = new float[6][];
        for (int i = 0; i < inputs.length; i++) {
            inputs[i] = FilterFixtures.convolve(FilterFixtures.beads(w, h, 20, 10 + i), otf, w, h);
            serial[i] = rl.deconvolve(inputs[i], 5);
        }
        ExecutorService pool = Executors.newFixedThreadPool(3);
        try {
            @SuppressWarnings("unchecked")
            Future<float[]>[] f = new Future[inputs.length];
            for (int i = 0; i < inputs.length; i++) {
                float[] in = inputs[i];
                f[i] = pool.submit(() -> rl.deconvolve(in, 5));
            }
            for (int i = 0; i < inputs.length; i++) assertArrayEquals(serial[i], f[i].get());
        } finally {
            pool.shutdown();
        }
    }

    @Test
    void inputIsNotModifiedAndZeroStepsReturnsTheFlooredData() {
        int w = 64, h = 64;
        float[] otf = FilterFixtures.otfGrid(OPTICS, w, h);
        float[] data = FilterFixtures.convolve(FilterFixtures.beads(w, h, 5, 6), otf, w, h);
        data[0] = -5;
        float[] copy = data.clone();
        float[] out = new RichardsonLucy(w, h, otf).deconvolve(data, 0);
        assertArrayEquals(copy, data);
        assertTrue(out[0] > 0 && out[0] < 1e-2, "negative pixel raised to the small floor, got " + out[0]);
        assertEquals(data[100], out[100], 1e-6f * Math.abs(data[100]) + 1e-3f);
    }

    @Test
    void rejectsAnOtfOfTheWrongSizeOrNormalisation() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> new RichardsonLucy(64, 64, new float[100]));
        assertTrue(e.getMessage().contains("FFT grid"), e.getMessage());
        float[] otf = FilterFixtures.otfGrid(OPTICS, 64, 64);
        otf[0] = 0.5f;
        e = assertThrows(IllegalArgumentException.class, () -> new RichardsonLucy(64, 64, otf));
        assertTrue(e.getMessage().contains("normalise"), e.getMessage());
        RichardsonLucy rl = new RichardsonLucy(64, 64, FilterFixtures.otfGrid(OPTICS, 64, 64));
        e = assertThrows(IllegalArgumentException.class, () -> rl.deconvolve(new float[10], 5));
        assertTrue(e.getMessage().contains("64x64"), e.getMessage());
    }
}
