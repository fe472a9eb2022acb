package org.lagsim.simulate;

import org.junit.jupiter.api.Test;

import java.util.Random;

import static org.junit.jupiter.api.Assertions.*;

class MetricsTest {
    private static final int N = 128;

    private static float[] randomSharp(long seed) {
        Random r = new Random(seed);
        float[] img = new float[N * N];
        for (int i = 0; i < 300; i++) img[r.nextInt(img.length)] += 1 + r.nextFloat();
        return img;
    }

    private static float[] plusNoise(float[] img, double sd, long seed) {
        Random r = new Random(seed);
        float[] out = img.clone();
        for (int i = 0; i < out.length; i++) out[i] += (float) (sd * r.nextGaussian());
        return out;
    }

    @Test
    void affineFitIgnoresScaleAndOffsetButNotNoise() {
        float[] ref = randomSharp(1);
        float[] scaled = new float[ref.length];
        for (int i = 0; i < ref.length; i++) scaled[i] = 3 * ref[i] + 7;
        assertEquals(0, Metrics.nrmsAfterAffineFit(scaled, ref), 1e-5);
        float[] noisy = plusNoise(ref, 0.5, 2);
        double e = Metrics.nrmsAfterAffineFit(noisy, ref);
        assertTrue(e > 0.3 && e < 1, "error " + e);
        float[] unrelated = randomSharp(3);
        assertEquals(1, Metrics.nrmsAfterAffineFit(unrelated, ref), 0.05);
    }

    @Test
    void bandLimitKeepsPassbandAndRemovesTheRest() {
        // A cosine of 0.25 cycles per raw pixel on the 2x grid (0.125 cycles per output pixel).
        float[] img = new float[N * N];
        for (int y = 0; y < N; y++) for (int x = 0; x < N; x++) img[y * N + x] = (float) Math.cos(2 * Math.PI * 0.125 * x);
        float[] kept = Metrics.bandLimit(img, N, N, 2, f -> f < 0.3 ? 1 : 0);
        float[] removed = Metrics.bandLimit(img, N, N, 2, f -> f < 0.2 ? 1 : 0);
        assertArrayEquals(img, kept, 1e-4f);
        for (float v : removed) assertEquals(0, v, 1e-4);
    }

    @Test
    void upsampledImageKeepsTheRawSamplesAtEvenPositions() {
        int w = 64, h = 48;
        float[] raw = new float[w * h];
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) raw[y * w + x] = (float) (2 + Math.cos(2 * Math.PI * (3.0 * x / w + 2.0 * y / h)));
        float[] up = Metrics.upsample2x(raw, w, h);
        assertEquals(4 * w * h, up.length);
        for (int y = 0; y < h; y++)
            for (int x = 0; x < w; x++) assertEquals(raw[y * w + x], up[2 * y * 2 * w + 2 * x], 1e-4);
        // Between samples the band-limited cosine is interpolated exactly: pixel (1, 1) is raw (0.5, 0.5).
        double mid = 2 + Math.cos(2 * Math.PI * (3.0 * 0.5 / w + 2.0 * 0.5 / h));
        assertEquals(mid, up[2 * w + 1], 1e-4);
    }

    @Test
    void blurredImageHasLowerMeasuredResolutionThanSharpOneAtEqualNoise() {
        float[] truth = randomSharp(4);
        double sigma = 2.0;
        float[] blurred = Metrics.bandLimit(truth, N, N, 1, f -> Math.exp(-2 * Math.PI * Math.PI * sigma * sigma * f * f));
        double sd = 0.02;
        double[] dirs = {0, Math.PI / 3};
        double[] sharp = Metrics.resolution(plusNoise(truth, sd, 5), truth, N, N, 1, dirs, 10, 0.5);
        double[] blur = Metrics.resolution(plusNoise(blurred, sd, 5), truth, N, N, 1, dirs, 10, 0.5);
        for (int d = 0; d < dirs.length; d++) {
            assertTrue(sharp[d] > 0.4, "sharp image resolves nearly to Nyquist: " + sharp[d]);
            assertTrue(blur[d] < 0.7 * sharp[d], "blurred " + blur[d] + " vs sharp " + sharp[d]);
            assertTrue(blur[d] > 0.05);
        }
    }

    @Test
    void resolutionIsDirectional() {
        float[] truth = randomSharp(6);
        double sigma = 2.5;
        // Blur along x only: the wedge around x must be worse than the one around y.
        float[] blurredX = Metrics.bandLimit(truth, N, N, 1, (Metrics.SpectralFilter) (fx, fy) -> Math.exp(-2 * Math.PI * Math.PI * sigma * sigma * fx * fx));
        double[] r = Metrics.resolution(plusNoise(blurredX, 0.02, 7), truth, N, N, 1, new double[] {0, Math.PI / 2}, 10, 0.5);
        assertTrue(r[0] < 0.6 * r[1], "x " + r[0] + " vs y " + r[1]);
    }

    @Test
    void spectralEnergyFindsAPatternAtItsFrequency() {
        float[] img = plusNoise(new float[N * N], 0.1, 8);
        double kx = 0.2, ky = 0.1;
        for (int y = 0; y < N; y++)
            for (int x = 0; x < N; x++) img[y * N + x] += (float) Math.cos(2 * Math.PI * (kx * x + ky * y) / 2);
        // On the 2x grid, (0.2, 0.1) cycles per raw pixel is (0.1, 0.05) per output pixel: as drawn above.
        double at = Metrics.spectralEnergyNear(img, N, N, 2, new double[][] {{kx, ky}}, 0.03);
        double elsewhere = Metrics.spectralEnergyNear(img, N, N, 2, new double[][] {{-ky, kx}}, 0.03);
        assertTrue(at > 0.5, "energy at k " + at);
        assertTrue(elsewhere < 0.02, "energy elsewhere " + elsewhere);
    }
}
