package org.lagsim.estimate;

import org.lagsim.fourier.DoubleGridInverse;

/**
 * Refines a pattern vector to sub-bin accuracy by maximising |correlation| of the OTF-weighted
 * bands with axis-wise parabolas on log magnitude, shrinking the step. The real-space product of
 * the two bands on the 2x grid is demodulated by the starting k and summed over blocks of BLOCK x
 * BLOCK pixels once; near the start a trial then costs a pass over the block grid (16 times
 * smaller) instead of an FFT. The blocks weight the sum by sinc(pi dk BLOCK), which for |dk| of a
 * few bins differs from 1 by less than 1e-4.
 */
final class KRefinement {
    /** Block size (2x-grid pixels) of the demodulated correlation. */
    private static final int BLOCK = 4;

    static {
        // Each block row must lie within one strip of the 2x grid, so the block sums need no
        // synchronisation and do not depend on the number of threads.
        if (DoubleGridInverse.STRIP % BLOCK != 0) throw new AssertionError("DoubleGridInverse.STRIP must be a multiple of KRefinement.BLOCK");
    }

    private final int n, m, n2, bw, bh;
    private final float[] a2;   // the zero order's band on the 2x grid, real image
    private final float[] band; // the other band's raw-grid spectrum
    private float[] blocks;     // demodulated product summed over blocks
    private double k0x, k0y;    // demodulation frequency

    /**
     * @param a2 the real image of one band on the 2x grid (2n x 2m values)
     * @param band the other band's spectrum on the raw grid (n x m complex); it is brought to the
     *             2x grid strip by strip while the product is summed, never stored there
     */
    KRefinement(float[] a2, float[] band, int n, int m) {
        this.n = n;
        this.m = m;
        this.a2 = a2;
        this.band = band;
        n2 = 2 * n;
        bw = n2 / BLOCK;
        bh = 2 * m / BLOCK;
    }

    /** conj(a) * b, element by element. */
    static float[] product(float[] a, float[] b) {
        float[] q = new float[a.length];
        for (int i = 0; i < a.length / 2; i++) {
            float ar = a[2 * i], ai = a[2 * i + 1], br = b[2 * i], bi = b[2 * i + 1];
            q[2 * i] = ar * br + ai * bi;
            q[2 * i + 1] = ar * bi - ai * br;
        }
        return q;
    }

    /** The k near (kx, ky) where the correlation peaks, in cycles per raw pixel. */
    double[] refine(double kx, double ky) {
        demodulate(kx, ky);
        double c = Math.log(corrMag(kx, ky) + 1e-30);
        // Block sums make a trial cheap, so each step size is iterated to convergence.
        for (double h : new double[] {0.3, 0.1, 0.03, 0.01, 0.003}) {
            double hx = h / n, hy = h / m;
            for (int it = 0; it < 6; it++) {
                double l = Math.log(corrMag(kx - hx, ky) + 1e-30), r = Math.log(corrMag(kx + hx, ky) + 1e-30);
                double dx = EstimationMath.parabola(l, c, r) * hx;
                double d = Math.log(corrMag(kx, ky - hy) + 1e-30), u = Math.log(corrMag(kx, ky + hy) + 1e-30);
                double dy = EstimationMath.parabola(d, c, u) * hy;
                double cn = Math.log(corrMag(kx + dx, ky + dy) + 1e-30);
                if (cn <= c) break;
                kx += dx;
                ky += dy;
                c = cn;
                if (Math.abs(dx) < 0.25 * hx && Math.abs(dy) < 0.25 * hy) break;
            }
        }
        return new double[] {kx, ky};
    }

    private void demodulate(double fx, double fy) {
        k0x = fx;
        k0y = fy;
        blocks = new float[2 * bw * bh];
        float[] exr = new float[n2], exi = new float[n2];
        for (int j = 0; j < n2; j++) { double ph = -Math.PI * fx * j; exr[j] = (float) Math.cos(ph); exi[j] = (float) Math.sin(ph); }
        // Strips are whole blocks high, so each block is summed by one thread in the same order.
        DoubleGridInverse.inverse(band, n, m, (y0, count, b) -> {
            for (int r = 0; r < count; r++) {
                int i = y0 + r;
                if (i >= bh * BLOCK) break;
                double ph = -Math.PI * fy * i;
                float cr = (float) Math.cos(ph), ci = (float) Math.sin(ph);
                int base = r * 2 * n2, abase = i * n2, brow = 2 * (i / BLOCK) * bw;
                for (int j = 0; j < bw * BLOCK; j++) {
                    float av = a2[abase + j];
                    float qa = av * b[base + 2 * j], qb = av * b[base + 2 * j + 1]; // conj(a) b, a real
                    float er = exr[j] * cr - exi[j] * ci, ei = exr[j] * ci + exi[j] * cr;
                    int t = brow + 2 * (j / BLOCK);
                    blocks[t] += qa * er - qb * ei;
                    blocks[t + 1] += qa * ei + qb * er;
                }
            }
        });
    }

    /** |sum over the 2x grid of q(x) exp(-2 pi i k.x)|, x in raw pixels, from the block sums. */
    private double corrMag(double fx, double fy) {
        double dx = fx - k0x, dy = fy - k0y;
        double centre = (BLOCK - 1) / 2.0;
        double[] exr = new double[bw], exi = new double[bw];
        for (int j = 0; j < bw; j++) { double ph = -Math.PI * dx * (j * BLOCK + centre); exr[j] = Math.cos(ph); exi[j] = Math.sin(ph); }
        double sr = 0, si = 0;
        for (int i = 0; i < bh; i++) {
            double rr = 0, ri = 0;
            int base = 2 * i * bw;
            for (int j = 0; j < bw; j++) {
                double a = blocks[base + 2 * j], b = blocks[base + 2 * j + 1];
                rr += a * exr[j] - b * exi[j];
                ri += a * exi[j] + b * exr[j];
            }
            double ph = -Math.PI * dy * (i * BLOCK + centre), cr = Math.cos(ph), ci = Math.sin(ph);
            sr += rr * cr - ri * ci;
            si += rr * ci + ri * cr;
        }
        return Math.hypot(sr, si);
    }
}
