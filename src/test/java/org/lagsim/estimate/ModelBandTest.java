package org.lagsim.estimate;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.lagsim.fourier.Spectra;
import org.lagsim.model.AngleParameters;
import org.lagsim.model.BandSeparation;
import org.lagsim.simulate.SimulatedStack;
import org.lagsim.simulate.SimulationSettings;
import org.lagsim.simulate.Simulator;

import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The modelled +1 band (ModelBand): its periodic-plus-smooth split removes the border streaks, and
 * at the true k it matches the band separated from the data.
 */
class ModelBandTest {

    /** A tilted ramp jumps at the borders: its spectrum streaks along both axes, its periodic part's does not. */
    @Test
    void thePeriodicPartOfARampHasNoBorderStreaks() {
        int w = 96, h = 80;
        float[] img = new float[w * h];
        for (int y = 0; y < h; y++) for (int x = 0; x < w; x++) img[y * w + x] = (float) (3 * x + 2 * y + 5 * Math.cos(2 * Math.PI * (4 * x / (double) w + 3 * y / (double) h)));
        float[] p = ModelBand.periodicSpectrum(img, w, h);
        float[] u = new float[2 * w * h];
        for (int i = 0; i < w * h; i++) u[2 * i] = img[i];
        org.lagsim.fourier.Fft2D.of(w, h).forward(u);
        double pAxis = 0, uAxis = 0, cosine = 0;
        for (int v = 0; v < h; v++)
            for (int k = 0; k < w; k++) {
                int i = 2 * (v * w + k);
                double fx = Spectra.frequency(k, w), fy = Spectra.frequency(v, h);
                boolean onAxis = (v == 0) != (k == 0);
                boolean far = Math.hypot(fx, fy) > 0.1;
                if (onAxis && far) {
                    pAxis += p[i] * p[i] + p[i + 1] * p[i + 1];
                    uAxis += u[i] * u[i] + u[i + 1] * u[i + 1];
                }
                if ((k == 4 && v == 3) || (k == w - 4 && v == h - 3)) cosine += Math.hypot(p[i], p[i + 1]);
            }
        System.out.printf("axis power beyond 0.1 cycles/px: periodic part %.3g, image %.3g (ratio %.2g); cosine peaks %.4g of %.4g%n",
                pAxis, uAxis, pAxis / uAxis, cosine, 5.0 * w * h);
        assertTrue(pAxis < 1e-3 * uAxis, "border streaks left in the periodic part: " + pAxis / uAxis);
        // The cosine is periodic: it stays in the periodic part (within the smooth part's small share at its frequency).
        assertTrue(Math.abs(cosine - 5.0 * w * h) < 0.02 * 5 * w * h, "cosine peaks " + cosine);
    }

    /**
     * Normalised match |<T, D>|^2 / (|T|^2 |D|^2) of the modelled band T and the data's +1 band D
     * where both OTFs (at f and f - k) are usable: elsewhere the data carry object detail that the
     * zero order never saw.
     */
    static double match(float[] t, float[] d, float[] where) {
        double nr = 0, ni = 0, tt = 0, dd = 0;
        for (int i = 0; i < where.length; i++) {
            if (where[i] == 0) continue;
            double ar = t[2 * i], ai = t[2 * i + 1], br = d[2 * i], bi = d[2 * i + 1];
            nr += ar * br + ai * bi;
            ni += ar * bi - ai * br;
            tt += ar * ar + ai * ai;
            dd += br * br + bi * bi;
        }
        return (nr * nr + ni * ni) / (tt * dd);
    }

    /**
     * Bounds: 1.5x the largest mismatch (1 - match) measured over the seeds, for the +1 band 0.083
     * (TIRF, k beyond the cutoff: a thin overlap), 0.0073, 0.011, for the -1 band 0.086, 0.0078, 0.0115.
     */
    @ParameterizedTest(name = "{0} {1} px")
    @CsvSource({"tirf100x, 128, 0.875, 0.87", "water60x, 128, 0.989, 0.988", "nyquist, 256, 0.983, 0.983"})
    void atTheTrueKTheModelledBandMatchesTheDataBand(String preset, int size, double minMatch, double minMinusMatch) {
        for (long seed = 1; seed <= 3; seed++) {
            SimulatedStack s = Simulator.simulate(SimulationSettings.preset(preset).size(size).peakPhotons(1e6).seed(seed).build());
            EstimationSpectra sp = new EstimationSpectra(s.frame(0), s.optics(), s.cameraOffset(), 512);
            ModelBand model = new ModelBand(sp, s.cameraOffset());
            for (int a = 0; a < 3; a++) {
                AngleParameters t = s.parameters().angle(a);
                float[] data = sp.plusBand(a, BandSeparation.forPhases(t.phases()));
                float[] where = new ZeroOrderTemplates(sp, model, t.kx(), t.ky()).wk;
                double atTruth = match(model.plusBand(t.kx(), t.ky()), data, where);
                // A tenth of a bin off along k, the match must drop: the model resolves k, it is not just smooth.
                double off = match(model.plusBand(t.kx() * (1 + 0.1 / (Math.hypot(t.kx(), t.ky()) * size)), t.ky() * (1 + 0.1 / (Math.hypot(t.kx(), t.ky()) * size))), data, where);
                // The -1 band: its template against the band separated with the conjugate weights, where its OTF is usable.
                ZeroOrderTemplates zt = new ZeroOrderTemplates(sp, model, t.kx(), t.ky());
                BandSeparation sep = BandSeparation.forPhases(t.phases());
                float[] minusData = new float[2 * sp.n * sp.m];
                for (int p = 0; p < sp.nP; p++) {
                    float[] sp1 = sp.spec[a * sp.nP + p];
                    float cr = (float) sep.plusRe(p), ci = (float) -sep.plusIm(p);
                    for (int i = 0; i < sp.n * sp.m; i++) {
                        minusData[2 * i] += cr * sp1[2 * i] - ci * sp1[2 * i + 1];
                        minusData[2 * i + 1] += cr * sp1[2 * i + 1] + ci * sp1[2 * i];
                    }
                }
                float[] minusWhere = new float[sp.n * sp.m];
                for (int i = 0; i < minusWhere.length; i++) minusWhere[i] = zt.minus[2 * i] != 0 || zt.minus[2 * i + 1] != 0 ? 1f : 0f;
                double minusMatch = match(zt.minus, minusData, minusWhere);
                System.out.printf("%s %d px seed %d angle %d: match %.4f at the true k, %.4f a tenth of a bin out; -1 band %.4f%n", preset, size, seed, a + 1, atTruth, off, minusMatch);
                assertTrue(atTruth > minMatch, "match " + atTruth);
                assertTrue(minusMatch > minMinusMatch, "-1 band match " + minusMatch);
                assertTrue(off < atTruth, "the match should peak at the true k: " + off + " vs " + atTruth);
            }
        }
    }
}
