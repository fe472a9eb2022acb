package org.lagsim.fourier;

import org.junit.jupiter.api.Test;

import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The pruned 2x-grid inverse against zero-padding and the full 2D inverse, on a band-limited
 * spectrum (columns outside the band zero, which it skips) and on a full one; and the split of two
 * real images' spectra from one complex transform against their own transforms.
 */
class DoubleGridInverseTest {
    private static float[] randomSpectrum(int n, int m, double band, long seed) {
        Random r = new Random(seed);
        float[] s = new float[2 * n * m];
        for (int v = 0; v < m; v++)
            for (int u = 0; u < n; u++) {
                double fx = Spectra.frequency(u, n), fy = Spectra.frequency(v, m);
                if (Math.hypot(fx, fy) > band) continue;
                s[2 * (v * n + u)] = (float) r.nextGaussian();
                s[2 * (v * n + u) + 1] = (float) r.nextGaussian();
            }
        return s;
    }

    /** Largest difference over the largest value. */
    private static double relativeError(float[] a, float[] ref) {
        double d = 0, mx = 0;
        for (int i = 0; i < ref.length; i++) {
            d = Math.max(d, Math.abs(a[i] - ref[i]));
            mx = Math.max(mx, Math.abs(ref[i]));
        }
        return d / mx;
    }

    @Test
    void matchesZeroPaddingAndTheFullInverse() {
        int[][] sizes = {{64, 48}, {80, 60}, {128, 128}, {63, 45}, {45, 63}};
        for (int[] sz : sizes)
            for (double band : new double[] {0.3, 1}) {
                int n = sz[0], m = sz[1];
                float[] spec = randomSpectrum(n, m, band, n + m);
                float[] ref = Spectra.zeroPadToDouble(spec, n, m);
                Fft2D.of(2 * n, 2 * m).inverse(ref);
                double e = relativeError(DoubleGridInverse.inverse(spec, n, m), ref);
                System.out.printf("%dx%d band %.1f: relative error %.2e%n", n, m, band, e);
                assertTrue(e < 4e-7, n + "x" + m + " band " + band + ": relative error " + e);
            }
    }

    @Test
    void splitsTheSpectraOfTwoRealImages() {
        int n = 96, m = 64;
        Random r = new Random(3);
        float[] x = new float[2 * n * m], y = new float[2 * n * m], z = new float[2 * n * m];
        for (int i = 0; i < n * m; i++) {
            x[2 * i] = (float) r.nextGaussian();
            y[2 * i] = (float) r.nextGaussian();
            z[2 * i] = x[2 * i];
            z[2 * i + 1] = y[2 * i];
        }
        Fft2D.of(n, m).forward(x);
        Fft2D.of(n, m).forward(y);
        Fft2D.of(n, m).forward(z);
        float[][] two = Spectra.splitPair(z, n, m);
        double ex = relativeError(two[0], x), ey = relativeError(two[1], y);
        System.out.printf("split: relative errors %.2e %.2e%n", ex, ey);
        assertTrue(ex < 4e-7 && ey < 4e-7, "relative errors " + ex + ", " + ey);
    }
}
