package org.lagsim.estimate;

import org.lagsim.fourier.Fft2D;
import org.lagsim.fourier.Spectra;

import java.util.stream.IntStream;

/**
 * What the phase and modulation fits compare the data with: the zero-order spectrum moved to +k
 * (C0(f - k)) and the +1 and -1 bands it predicts through the OTF, with the frequencies where both
 * OTFs are usable. The sub-bin part of k is a phase ramp on the windowed (hence border-free)
 * zero-order image before one raw-grid FFT, the whole-bin part an index offset.
 */
final class ZeroOrderTemplates {
    /** OTF values below this are left out of the fits. */
    static final double OTF_MASK = 0.02;
    /** Raw frequencies beyond this (cycles/px) are left out of the fits: aliasing would bias them. */
    static final double ALIAS_GUARD = 0.46;

    final double kx, ky;
    /** C0(f - k) on the raw grid. */
    final float[] c0k;
    /**
     * OTF at f - k where both OTFs are usable, else 0 (the weight of the band comparison). Zero too
     * where f - k lies on an axis: a camera's row and column offsets put power there into the zero
     * order only, which would read as a lower modulation.
     */
    final float[] wk;
    /** +1 and -1 bands predicted from the zero order moved by +k and -k, and their fit weights. */
    final float[] plus, minus, weight;

    ZeroOrderTemplates(EstimationSpectra sp, double kx, double ky) {
        this.kx = kx;
        this.ky = ky;
        int n = sp.n, m = sp.m, nm = n * m;
        int ix = (int) Math.round(kx * n), iy = (int) Math.round(ky * m);
        double dxb = kx * n - ix, dyb = ky * m - iy;
        float[] shifted = sp.c0img.clone();
        float[] exr = new float[n], exi = new float[n];
        for (int j = 0; j < n; j++) { double ph = 2 * Math.PI * dxb * j / n; exr[j] = (float) Math.cos(ph); exi[j] = (float) Math.sin(ph); }
        for (int i = 0; i < m; i++) {
            double phy = 2 * Math.PI * dyb * i / m;
            float cyr = (float) Math.cos(phy), cyi = (float) Math.sin(phy);
            for (int j = 0; j < n; j++) {
                float cr = exr[j] * cyr - exi[j] * cyi, ci = exr[j] * cyi + exi[j] * cyr;
                int t = 2 * (i * n + j);
                float re = shifted[t], im = shifted[t + 1];
                shifted[t] = re * cr - im * ci;
                shifted[t + 1] = re * ci + im * cr;
            }
        }
        Fft2D.of(n, m).forward(shifted);
        c0k = new float[2 * nm];
        wk = new float[nm];
        // Fitting the +1 and -1 band templates at once per image keeps the -1 band from biasing each image's phase.
        plus = new float[2 * nm];
        minus = new float[2 * nm];
        weight = new float[nm];
        double axisX = 1.0 / sp.cw, axisY = 1.0 / sp.ch;
        // OTF at f - k for every bin; the OTF at f + k is the one at the mirrored bin -f (the OTF is even).
        double[] hmAll = new double[nm];
        IntStream.range(0, m).parallel().forEach(v -> {
            double fy = Spectra.frequency(v, m);
            for (int u = 0; u < n; u++) hmAll[v * n + u] = sp.optics.otf(Spectra.frequency(u, n) - kx, fy - ky);
        });
        // Columns of f - k and of -f - k, once for all rows.
        int[] colShift = new int[n], colMirror = new int[n];
        for (int u = 0; u < n; u++) {
            colShift[u] = Fft2D.binOf(u - ix, n);
            colMirror[u] = Fft2D.binOf(-(Fft2D.signedIndex(u, n)) - ix, n);
        }
        IntStream.range(0, m).parallel().forEach(v -> row(sp, v, iy, axisX, axisY, shifted, hmAll, colShift, colMirror));
    }

    private void row(EstimationSpectra sp, int v, int iy, double axisX, double axisY, float[] shifted, double[] hmAll, int[] colShift, int[] colMirror) {
        int n = sp.n, m = sp.m;
        double fy = Spectra.frequency(v, m);
        int sRow = Fft2D.binOf(v - iy, m) * n;
        int mirrorRow = (v == 0 ? 0 : m - v) * n, mRow = Fft2D.binOf(-(Fft2D.signedIndex(v, m)) - iy, m) * n;
        for (int u = 0; u < n; u++) {
            int s = 2 * (sRow + colShift[u]);
            int i = v * n + u;
            c0k[2 * i] = shifted[s];
            c0k[2 * i + 1] = shifted[s + 1];
            double fx = Spectra.frequency(u, n);
            double hm = hmAll[i];  // OTF at f - k
            double h0 = sp.otf[i];
            // Near the camera's Nyquist frequency the raw data are aliased when the OTF reaches past it.
            boolean aliased = Math.max(Math.abs(fx), Math.abs(fy)) > ALIAS_GUARD;
            boolean onAxis = Math.abs(fx - kx) < axisX || Math.abs(fy - ky) < axisY;
            wk[i] = hm > OTF_MASK && h0 > OTF_MASK && !aliased && !onAxis ? (float) hm : 0f;
            if (h0 <= OTF_MASK || aliased) continue;
            double hp = hmAll[mirrorRow + (u == 0 ? 0 : n - u)]; // OTF at f + k = OTF at -f - k
            double w = 1;
            boolean any = false;
            if (hm > OTF_MASK) {
                plus[2 * i] = (float) (h0 * c0k[2 * i] / hm);
                plus[2 * i + 1] = (float) (h0 * c0k[2 * i + 1] / hm);
                w *= hm * hm;
                any = true;
            }
            if (hp > OTF_MASK) {
                // C0(f + k) = conj(C0(-f - k)), read from the moved spectrum at -f.
                int mi = 2 * (mRow + colMirror[u]);
                minus[2 * i] = (float) (h0 * shifted[mi] / hp);
                minus[2 * i + 1] = (float) (-h0 * shifted[mi + 1] / hp);
                w *= hp * hp;
                any = true;
            }
            weight[i] = any ? (float) w : 0f;
        }
    }
}
