package org.lagsim.recon;

import org.junit.jupiter.api.Test;
import org.lagsim.estimate.AngleParameters;

import static org.junit.jupiter.api.Assertions.*;

/**
 * The filter schemes and OTF attenuation on simulated stacks with known layers (SchemeFixture):
 * RL out against Wiener out, RL in against pattern-locked noise, attenuation and square-law
 * sectioning against an out-of-focus layer, and the refused attenuation + RL out combination.
 */
class FilterSchemesTest {
    private static final int SIZE = 128, N2 = 2 * SIZE, MARGIN = 12;

    private static FilterSettings settings(FilterScheme scheme, boolean attenuation) {
        return FilterSettings.builder().scheme(scheme).attenuation(attenuation).build();
    }

    private static float[] reconstruct(SchemeFixture fx, SimFrame frame, FilterSettings fs) {
        return ReconstructionPlan.create(SIZE, SIZE, fx.optics, fx.params, fs).reconstruct(frame, SchemeFixture.OFFSET);
    }

    @Test
    void rlOutIsNonNegativeAndBeatsWienerOutOnSparseBeads() {
        SchemeFixture fx = SchemeFixture.water60x(SIZE, 11).beads(60);
        SchemeFixture.Acquisition acq = fx.acquire(5000, 0, true, 12);
        float[] wiener = reconstruct(fx, acq.frame, settings(FilterScheme.WIENER, false));
        // 3 RL steps: against a band-limited truth, RL on isolated beads keeps sharpening them
        // towards points, and here it passes the truth's sharpness after about 3 steps (error vs
        // truth 0.094 at 3 steps, 0.150 at 5, 0.25 at 8; Wiener out 0.127).
        float[] rl = reconstruct(fx, acq.frame, FilterSettings.builder().scheme(FilterScheme.RL).rlSteps(3).build());
        double eW = FilterFixtures.scaledError(wiener, acq.truth, N2, MARGIN), eR = FilterFixtures.scaledError(rl, acq.truth, N2, MARGIN);
        double eWf = FilterFixtures.scaledError(SchemeFixture.upsample(acq.widefieldInFocus, SIZE), acq.truth, N2, MARGIN);
        System.out.printf("beads, 5000 photons: error vs band-limited truth: widefield %.3f, Wiener out %.3f, RL out %.3f; RL out min %.3g, Wiener out min %.3g%n",
                eWf, eW, eR, FilterFixtures.min(rl), FilterFixtures.min(wiener));
        assertTrue(FilterFixtures.min(rl) >= 0, "RL out has a negative pixel: " + FilterFixtures.min(rl));
        assertTrue(eR < eW, "RL out error " + eR + " should be below Wiener out's " + eW);
    }

    /**
     * Pattern-locked noise: the energy of the noise in a reconstruction (noisy minus noise-free
     * reconstruction, in truth units) at the band positions +-k and +-2k of every angle, where the
     * shifted OTF copies boost it into the "honeycomb".
     */
    private static double honeycomb(SchemeFixture fx, SchemeFixture.Acquisition acq, FilterSettings fs) {
        ReconstructionPlan plan = ReconstructionPlan.create(SIZE, SIZE, fx.optics, fx.params, fs);
        float[] noisy = plan.reconstruct(acq.frame, SchemeFixture.OFFSET);
        float[] clean = plan.reconstruct(acq.inFocusOnly, SchemeFixture.OFFSET);
        double a = FilterFixtures.fitScale(clean, acq.truth, N2, MARGIN);
        float[] noise = new float[noisy.length];
        for (int i = 0; i < noise.length; i++) noise[i] = (float) (a * (noisy[i] - clean[i]));
        double[][] centres = new double[6][];
        for (int i = 0; i < 3; i++) {
            AngleParameters ap = fx.params.angle(i);
            // On the 2x grid of 2 SIZE bins a raw frequency f (cycles/px) sits at bin f SIZE.
            centres[2 * i] = new double[] {ap.kx() * SIZE, ap.ky() * SIZE};
            centres[2 * i + 1] = new double[] {2 * ap.kx() * SIZE, 2 * ap.ky() * SIZE};
        }
        return FilterFixtures.spectralEnergyNear(noise, N2, centres, 0.06 * fx.optics.cutoffCyclesPerPx() * SIZE);
    }

    @Test
    void rlInReducesPatternLockedNoiseAtLowPhotonCounts() {
        SchemeFixture fx = SchemeFixture.water60x(SIZE, 13).beads(40).filaments(6);
        SchemeFixture.Acquisition acq = fx.acquire(100, 0, true, 14);
        double hW = honeycomb(fx, acq, settings(FilterScheme.WIENER, false));
        double hRW = honeycomb(fx, acq, settings(FilterScheme.RL_WIENER, false));
        System.out.printf("peak 100 photons: noise energy at k, 2k: Wiener out %.4g, RL in + Wiener out %.4g%n", hW, hRW);
        assertTrue(hRW < 0.95 * hW, "RL in + Wiener out honeycomb energy " + hRW + " should be below Wiener out's " + hW);
    }

    /** Out-of-focus light left in a reconstruction, as a fraction of the true layer: its flux and its RMS. */
    private static double[] layerRemaining(SchemeFixture fx, SchemeFixture.Acquisition acq, FilterSettings fs) {
        ReconstructionPlan plan = ReconstructionPlan.create(SIZE, SIZE, fx.optics, fx.params, fs);
        float[] inFocus = plan.reconstruct(acq.inFocusOnly, SchemeFixture.OFFSET);
        float[] both = plan.reconstruct(acq.frame, SchemeFixture.OFFSET);
        // The scale that maps the in-focus reconstruction onto the in-focus truth maps the layer too;
        // with RL in the method is not linear, so the layer's share is measured in the presence of the in-focus signal.
        double a = FilterFixtures.fitScale(inFocus, acq.truth, N2, MARGIN);
        double flux = 0, fluxTrue = 0, e2 = 0, e2True = 0;
        for (int i = MARGIN; i < N2 - MARGIN; i++)
            for (int j = MARGIN; j < N2 - MARGIN; j++) {
                int k = i * N2 + j;
                double d = a * (both[k] - inFocus[k]), t = acq.layerTruth[k];
                flux += d;
                fluxTrue += t;
                e2 += d * d;
                e2True += t * t;
            }
        return new double[] {flux / fluxTrue, Math.sqrt(e2 / e2True), FilterFixtures.scaledError(inFocus, acq.truth, N2, MARGIN),
                FilterFixtures.scaledError(both, acq.truth, N2, MARGIN)};
    }

    @Test
    void attenuationRemovesAStrongOutOfFocusLayerAndKeepsTheInFocusStructures() {
        SchemeFixture fx = SchemeFixture.water60x(SIZE, 21).beads(40).filaments(6);
        // Noise-free, so the layer's share is not confused with noise; the layer is 3x the in-focus signal.
        SchemeFixture.Acquisition acq = fx.acquire(1000, 3, false, 22);
        for (FilterScheme scheme : new FilterScheme[] {FilterScheme.WIENER, FilterScheme.RL_WIENER}) {
            double[] off = layerRemaining(fx, acq, settings(scheme, false));
            double[] on = layerRemaining(fx, acq, settings(scheme, true));
            System.out.printf("%s: layer left (flux, rms) without attenuation %.3f %.3f, with %.3f %.3f; in-focus error %.3f -> %.3f; thick sample vs in-focus truth %.3f -> %.3f%n",
                    scheme.label(), off[0], off[1], on[0], on[1], off[2], on[2], off[3], on[3]);
            assertTrue(on[0] < 0.2 && on[1] < 0.2, scheme.label() + ": attenuation left " + on[0] + " of the layer's flux, " + on[1] + " of its rms");
            assertTrue(off[0] > 0.5, scheme.label() + ": without attenuation the layer should remain, found only " + off[0]);
            assertTrue(on[2] < 0.35, scheme.label() + ": in-focus structures lost with attenuation, error " + on[2]);
            assertTrue(on[3] < 0.6 * off[3], scheme.label() + ": with attenuation the thick sample should look like its in-focus layer: " + on[3] + " vs " + off[3]);
        }
    }

    @Test
    void squareLawSectioningRemovesTheOutOfFocusLayerAtWidefieldResolution() {
        SchemeFixture fx = SchemeFixture.water60x(SIZE, 23).beads(40).filaments(6);
        SchemeFixture.Acquisition acq = fx.acquire(5000, 3, true, 24);
        float[] thick = Sectioning.reconstruct(acq.frame, SchemeFixture.OFFSET, Sectioning.Method.SQUARE_LAW, -1);
        float[] thin = Sectioning.reconstruct(acq.inFocusOnly, SchemeFixture.OFFSET, Sectioning.Method.SQUARE_LAW, -1);
        assertEquals(SIZE * SIZE, thick.length, "sectioning stays on the raw (widefield) grid");
        int m = MARGIN / 2;
        double a = FilterFixtures.fitScale(thin, acq.widefieldInFocus, SIZE, m), left = 0, layer = 0;
        for (int i = m; i < SIZE - m; i++)
            for (int j = m; j < SIZE - m; j++) {
                left += a * (thick[i * SIZE + j] - thin[i * SIZE + j]);
                layer += acq.widefieldLayer[i * SIZE + j];
            }
        // Poisson noise of the layer still adds a small positive bias to the square root.
        System.out.printf("square-law sectioning, 5000 photons: layer left %.3f (widefield keeps all of it)%n", left / layer);
        assertTrue(left / layer < 0.2, "square-law left " + left / layer + " of the out-of-focus layer");
    }

    @Test
    void attenuationWithRlOutIsRefusedWithARecommendation() {
        for (FilterScheme scheme : new FilterScheme[] {FilterScheme.RL, FilterScheme.RL_RL}) {
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                    () -> FilterSettings.builder().scheme(scheme).attenuation(true).build());
            assertTrue(e.getMessage().contains("RL in + Wiener out"), e.getMessage());
        }
        assertTrue(FilterSettings.builder().scheme(FilterScheme.RL_WIENER).attenuation(true).build().attenuation());
        assertFalse(FilterSettings.builder().scheme(FilterScheme.RL).attenuation(false).build().attenuation());
    }
}
