package org.lagsim.recon;

import org.junit.jupiter.api.Test;
import org.lagsim.model.AngleParameters;
import org.lagsim.optics.Optics;
import org.lagsim.simulate.Metrics;
import org.lagsim.simulate.SimulatedStack;
import org.lagsim.simulate.SimulationSettings;
import org.lagsim.simulate.Simulator;

import static org.junit.jupiter.api.Assertions.*;

/**
 * The filter schemes and OTF attenuation on the project's simulator (60X water lens, pattern at
 * 0.67 of the cutoff), measured against its known in-focus object and out-of-focus layer: RL out
 * against Wiener out, RL in against pattern-locked noise, attenuation and square-law sectioning
 * against a layer 3x as bright as the in-focus plane.
 */
class FilterSchemesTest {
    private static final int SIZE = 128, N2 = 2 * SIZE, BORDER = 12;

    private static SimulationSettings.Builder water60x(SimulationSettings.Sample sample, double photons, long seed) {
        return SimulationSettings.preset("water60x").size(SIZE).sample(sample).peakPhotons(photons).seed(seed);
    }

    private static float[] recon(SimulatedStack s, FilterSettings fs) {
        return ReconstructionPlan.create(SIZE, SIZE, s.optics(), s.parameters(), fs).reconstruct(s.frame(0), s.cameraOffset());
    }

    private static FilterSettings scheme(FilterScheme scheme, boolean attenuation) {
        return FilterSettings.builder().scheme(scheme).attenuation(attenuation).build();
    }

    /** The in-focus object with every frequency beyond the SIM support (cutoff + |k|) removed. */
    private static float[] bandLimitedTruth(SimulatedStack s) {
        double support = s.optics().cutoffCyclesPerPx() + s.parameters().angle(0).kMagnitude();
        return Metrics.bandLimit(s.truth(0), N2, N2, 2, f -> f < support ? 1 : 0);
    }

    private static double error(float[] img, float[] truth) {
        return Metrics.nrmsAfterAffineFit(img, truth, N2, N2, BORDER);
    }

    @Test
    void rlOutIsNonNegativeAndBeatsWienerOutOnSparseBeadsAtHighPhotonCounts() {
        for (long seed : new long[] {1, 2}) {
            SimulatedStack s = Simulator.simulate(water60x(SimulationSettings.Sample.BEADS, 5000, seed).build());
            float[] truth = bandLimitedTruth(s);
            float[] wiener = recon(s, FilterSettings.DEFAULT);
            float[] rl = recon(s, scheme(FilterScheme.RL, false));
            double eW = error(wiener, truth), eR = error(rl, truth);
            System.out.printf("beads seed %d, 5000 photons: error vs band-limited truth: widefield %.3f, Wiener out %.3f, RL out (5 steps) %.3f; min RL out %.3g, min Wiener out %.3g%n",
                    seed, error(Metrics.upsample2x(Widefield.sum(s.frame(0)), SIZE, SIZE), truth), eW, eR, FilterFixtures.min(rl), FilterFixtures.min(wiener));
            assertTrue(FilterFixtures.min(rl) >= 0, "RL out has a negative pixel: " + FilterFixtures.min(rl));
            assertTrue(eR < eW, "seed " + seed + ": RL out error " + eR + " should be below Wiener out's " + eW);
        }
    }

    /**
     * Pattern-locked noise: the noise of a reconstruction (noisy minus an almost noise-free one of
     * the same scene at 10^4 times the photons, scaled down) in photon units, its energy within
     * 0.06 cutoff of the band positions +-k and +-2k of every angle, where the shifted OTF copies
     * boost it into the "honeycomb".
     */
    private static double honeycomb(SimulatedStack noisy, SimulatedStack clean, double cleanScale, FilterSettings fs) {
        ReconstructionPlan plan = ReconstructionPlan.create(SIZE, SIZE, noisy.optics(), noisy.parameters(), fs);
        float[] a = plan.reconstruct(noisy.frame(0), noisy.cameraOffset());
        float[] b = plan.reconstruct(clean.frame(0), clean.cameraOffset());
        double toPhotons = FilterFixtures.fitScale(b, bandLimitedTruth(noisy), N2, BORDER) / cleanScale;
        float[] noise = new float[a.length];
        for (int i = 0; i < a.length; i++) noise[i] = (float) (a[i] * toPhotons - b[i] * cleanScale * toPhotons);
        double[][] centres = new double[2 * noisy.nAngles()][];
        for (int i = 0; i < noisy.nAngles(); i++) {
            AngleParameters ap = noisy.parameters().angle(i);
            // On the 2x grid of 2 SIZE bins a raw frequency f (cycles/px) sits at bin f SIZE.
            centres[2 * i] = new double[] {ap.kx() * SIZE, ap.ky() * SIZE};
            centres[2 * i + 1] = new double[] {2 * ap.kx() * SIZE, 2 * ap.ky() * SIZE};
        }
        return FilterFixtures.spectralEnergyNear(noise, N2, centres, 0.06 * noisy.optics().cutoffCyclesPerPx() * SIZE);
    }

    @Test
    void rlInPlusWienerOutHasLessHoneycombNoiseThanWienerOutAtPeak100() {
        for (long seed : new long[] {3, 4}) {
            SimulationSettings.Builder b = water60x(SimulationSettings.Sample.MIXED, 100, seed);
            SimulatedStack noisy = Simulator.simulate(b.build());
            SimulatedStack clean = Simulator.simulate(b.peakPhotons(1e6).readNoise(0).build());
            double scale = 100 / 1e6;
            double hW = honeycomb(noisy, clean, scale, FilterSettings.DEFAULT);
            double hRW = honeycomb(noisy, clean, scale, scheme(FilterScheme.RL_WIENER, false));
            System.out.printf("seed %d, peak 100 photons: noise energy at k, 2k: Wiener out %.4g, RL in + Wiener out %.4g (ratio %.2f)%n", seed, hW, hRW, hRW / hW);
            assertTrue(hRW < 0.85 * hW, "seed " + seed + ": RL in + Wiener out honeycomb energy " + hRW + " should be below Wiener out's " + hW);
        }
    }

    /** A Gaussian low-pass at 0.25 of the OTF cutoff: keeps the smooth layer, drops the residual noise. */
    private static float[] smooth(float[] img, SimulatedStack s) {
        double f0 = 0.25 * s.optics().cutoffCyclesPerPx();
        return Metrics.bandLimit(img, N2, N2, 2, f -> Math.exp(-(f / f0) * (f / f0)));
    }

    /**
     * How much of the out-of-focus layer a reconstruction keeps, measured against the simulator's
     * layer: the same scene with and without the layer, at a high photon count, reconstructed with
     * the same settings; their difference (in photons, through the scale that maps the layer-free
     * reconstruction onto the in-focus truth) is the layer's share. Returns its flux and its
     * smoothed RMS as fractions of the true layer's, the in-focus error without the layer, and the
     * thick sample's error against the in-focus truth.
     */
    private static double[] layerKept(SimulatedStack thick, SimulatedStack thin, FilterSettings fs) {
        float[] truth = bandLimitedTruth(thin);
        float[] withLayer = recon(thick, fs), without = recon(thin, fs);
        double a = FilterFixtures.fitScale(without, truth, N2, BORDER);
        float[] diff = new float[withLayer.length];
        for (int i = 0; i < diff.length; i++) diff[i] = (float) (a * (withLayer[i] - without[i]));
        float[] layer = thick.outOfFocus2x();
        float[] ds = smooth(diff, thick), ls = smooth(layer, thick);
        double flux = 0, fluxTrue = 0, e2 = 0, e2True = 0;
        for (int y = BORDER; y < N2 - BORDER; y++)
            for (int x = BORDER; x < N2 - BORDER; x++) {
                int k = y * N2 + x;
                flux += diff[k];
                fluxTrue += layer[k];
                e2 += ds[k] * ds[k];
                e2True += ls[k] * ls[k];
            }
        return new double[] {flux / fluxTrue, Math.sqrt(e2 / e2True), error(without, truth), error(withLayer, truth)};
    }

    @Test
    void attenuationRemovesAThreeTimesBrighterOutOfFocusLayerAndKeepsTheInFocusStructures() {
        SimulationSettings.Builder b = water60x(SimulationSettings.Sample.MIXED, 20000, 5);
        SimulatedStack thin = Simulator.simulate(b.build());
        // Defocus blur sigma 1.5 um: light from about 1 um or more above or below the focus with the
        // 60X lens. Closer layers (the simulator's default 0.8 um) sit partly inside the sectioning
        // depth: there attenuation takes 91 % of the flux but only 65 % of the layer's structure.
        SimulatedStack thick = Simulator.simulate(b.outOfFocus(3, 1500).build());
        float[] wf = Metrics.upsample2x(Widefield.sum(thin.frame(0)), SIZE, SIZE);
        double wfError = error(wf, bandLimitedTruth(thin));
        for (FilterScheme sc : new FilterScheme[] {FilterScheme.WIENER, FilterScheme.RL_WIENER}) {
            double[] off = layerKept(thick, thin, scheme(sc, false));
            double[] on = layerKept(thick, thin, scheme(sc, true));
            System.out.printf("%s: layer kept (flux, smoothed rms) without attenuation %.3f %.3f, with %.3f %.3f; in-focus error %.3f -> %.3f (widefield %.3f); thick sample vs in-focus truth %.3f -> %.3f%n",
                    sc.label(), off[0], off[1], on[0], on[1], off[2], on[2], wfError, off[3], on[3]);
            assertTrue(off[0] > 0.5 && off[1] > 0.5, sc.label() + ": without attenuation the layer should remain, kept only " + off[0] + " / " + off[1]);
            assertTrue(on[0] < 0.2 && on[1] < 0.2, sc.label() + ": attenuation kept " + on[0] + " of the layer's flux and " + on[1] + " of its rms; at least 80 % should go");
            // In-focus structures are kept: the notch enters the Wiener denominator once (as a weight),
            // so the in-focus transfer stays flat and its error barely moves (measured 0.504 -> 0.504
            // Wiener out, 0.407 -> 0.433 RL in + Wiener out), far below widefield's.
            assertTrue(on[2] < 1.1 * off[2], sc.label() + ": in-focus error with attenuation " + on[2] + " vs " + off[2] + " without");
            assertTrue(on[2] < 0.7 * wfError, sc.label() + ": in-focus error with attenuation " + on[2] + " is close to widefield's " + wfError);
        }
    }

    @Test
    void attenuationWithRlOutIsRefusedWithARecommendation() {
        for (FilterScheme sc : new FilterScheme[] {FilterScheme.RL, FilterScheme.RL_RL}) {
            IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                    () -> FilterSettings.builder().scheme(sc).attenuation(true).build());
            assertTrue(e.getMessage().contains("RL in + Wiener out"), e.getMessage());
        }
        assertTrue(FilterSettings.builder().scheme(FilterScheme.RL_WIENER).attenuation(true).build().attenuation());
        assertTrue(FilterSettings.builder().scheme(FilterScheme.WIENER).attenuation(true).build().attenuation());
    }

    @Test
    void squareLawSectioningRemovesTheLayerAtWidefieldSampling() {
        SimulationSettings.Builder b = water60x(SimulationSettings.Sample.MIXED, 5000, 6);
        SimulatedStack thin = Simulator.simulate(b.build());
        SimulatedStack thick = Simulator.simulate(b.outOfFocus(3).build());
        float[] with = Sectioning.reconstruct(thick.frame(0), thick.cameraOffset(), Sectioning.Method.SQUARE_LAW, -1);
        float[] without = Sectioning.reconstruct(thin.frame(0), thin.cameraOffset(), Sectioning.Method.SQUARE_LAW, -1);
        assertEquals(SIZE * SIZE, with.length, "sectioning stays on the raw grid");
        int m = BORDER / 2;
        double a = FilterFixtures.fitScale(without, thin.inFocusWidefieldRaw(), SIZE, m);
        float[] layer = thick.outOfFocusRaw();
        double kept = 0, total = 0, wfKept = 0;
        float[] wfThick = Widefield.sum(thick.frame(0)), wfThin = Widefield.sum(thin.frame(0));
        for (int y = m; y < SIZE - m; y++)
            for (int x = m; x < SIZE - m; x++) {
                int k = y * SIZE + x;
                kept += a * (with[k] - without[k]);
                wfKept += (wfThick[k] - wfThin[k]) / 9;
                total += layer[k];
            }
        System.out.printf("square-law, 5000 photons: layer kept %.3f (widefield keeps %.3f)%n", kept / total, wfKept / total);
        assertTrue(kept / total < 0.2, "square-law sectioning kept " + kept / total + " of the out-of-focus layer");
        assertTrue(wfKept / total > 0.9, "the widefield sum should keep the layer: " + wfKept / total);
    }
}
