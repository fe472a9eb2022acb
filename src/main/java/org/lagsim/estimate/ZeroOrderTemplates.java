package org.lagsim.estimate;

import org.lagsim.fourier.Fft2D;
import org.lagsim.fourier.Spectra;

import java.util.stream.IntStream;

/**
 * What the phase and modulation fits compare the data with: the +1 band a pattern at k would give
 * (ModelBand: the object moved to +k, blurred and windowed like the data), the -1 band (its mirror
 * image), and the frequencies where both OTFs are usable.
 */
final class ZeroOrderTemplates {
    /** OTF values below this are left out of the fits. */
    static final double OTF_MASK = 0.02;
    /** Raw frequencies beyond this (cycles/px) are left out of the fits: aliasing would bias them. */
    static final double ALIAS_GUARD = 0.46;

    final double kx, ky;
    /** The modelled +1 band at k, everywhere on the raw grid (the refinement-bias model). */
    final float[] band;
    /**
     * OTF at f - k where both OTFs are usable, else 0 (the weight of the band comparison). Zero too
     * where f - k lies on an axis: a camera's row and column offsets put power there into the zero
     * order only, which would read as a lower modulation.
     */
    final float[] wk;
    /** +1 and -1 bands where their OTFs are usable (0 elsewhere), and the phase fit's weights. */
    final float[] plus, minus, weight;

    ZeroOrderTemplates(EstimationSpectra sp, ModelBand model, double kx, double ky) { this(sp, model.plusBand(kx, ky), kx, ky); }

    /** @param band the modelled +1 band at (kx, ky) (ModelBand.plusBand) */
    ZeroOrderTemplates(EstimationSpectra sp, float[] band, double kx, double ky) {
        this.kx = kx;
        this.ky = ky;
        int n = sp.n, m = sp.m, nm = n * m;
        this.band = band;
        wk = new float[nm];
        // Fitting the +1 and -1 band templates at once per image keeps the -1 band from biasing each image's phase.
        plus = new float[2 * nm];
        minus = new float[2 * nm];
        weight = new float[nm];
        double axisX = 1.0 / sp.cw, axisY = 1.0 / sp.ch;
        // OTF at f - k everywhere; at f + k it is the same at -f (the OTF is even), read from the mirrored bin.
        float[] hmAll = new float[nm];
        IntStream.range(0, m).parallel().forEach(v -> {
            double fy = Spectra.frequency(v, m);
            for (int u = 0; u < n; u++) hmAll[v * n + u] = (float) sp.optics.otf(Spectra.frequency(u, n) - kx, fy - ky);
        });
        IntStream.range(0, m).parallel().forEach(v -> {
            double fy = Spectra.frequency(v, m);
            int mirrorRow = Fft2D.binOf(-Fft2D.signedIndex(v, m), m) * n;
            for (int u = 0; u < n; u++) {
                int i = v * n + u;
                double fx = Spectra.frequency(u, n);
                double hm = hmAll[i];
                double h0 = sp.otf[i];
                // Near the camera's Nyquist frequency the raw data are aliased when the OTF reaches past it.
                boolean aliased = Math.max(Math.abs(fx), Math.abs(fy)) > ALIAS_GUARD;
                boolean onAxis = Math.abs(fx - kx) < axisX || Math.abs(fy - ky) < axisY;
                wk[i] = hm > OTF_MASK && h0 > OTF_MASK && !aliased && !onAxis ? (float) hm : 0f;
                if (h0 <= OTF_MASK || aliased) continue;
                int mirror = mirrorRow + Fft2D.binOf(-Fft2D.signedIndex(u, n), n);
                double hp = hmAll[mirror];
                double w = 1;
                boolean any = false;
                if (hm > OTF_MASK) {
                    plus[2 * i] = band[2 * i];
                    plus[2 * i + 1] = band[2 * i + 1];
                    w *= hm * hm;
                    any = true;
                }
                if (hp > OTF_MASK) {
                    // The -1 band at f is the conjugate of the +1 band at -f.
                    minus[2 * i] = band[2 * mirror];
                    minus[2 * i + 1] = -band[2 * mirror + 1];
                    w *= hp * hp;
                    any = true;
                }
                weight[i] = any ? (float) w : 0f;
            }
        });
    }

    /**
     * Normalised match (0..1) of a data band against a modelled band, both seen through the
     * weights wk (the OTF at f - k where both OTFs are usable): |<T, D>|^2 / (<T, T> <D, D>).
     */
    static double match(float[] model, float[] data, float[] wk) {
        double nr = 0, ni = 0, mm = 0, dd = 0;
        for (int i = 0; i < wk.length; i++) {
            if (wk[i] == 0) continue;
            double br = data[2 * i] * wk[i], bi = data[2 * i + 1] * wk[i];
            double ar = model[2 * i] * wk[i], ai = model[2 * i + 1] * wk[i];
            nr += ar * br + ai * bi;
            ni += ar * bi - ai * br;
            mm += ar * ar + ai * ai;
            dd += br * br + bi * bi;
        }
        return mm > 0 && dd > 0 ? (nr * nr + ni * ni) / (mm * dd) : 0;
    }
}
