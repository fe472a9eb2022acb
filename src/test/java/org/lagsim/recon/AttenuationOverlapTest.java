package org.lagsim.recon;

import org.junit.jupiter.api.Test;
import org.lagsim.simulate.SimulatedStack;
import org.lagsim.simulate.SimulationSettings;
import org.lagsim.simulate.Simulator;

import static org.junit.jupiter.api.Assertions.*;

/**
 * OTF attenuation needs shifted bands that overlap the zero order's notch: the attenuation overlap
 * (their share of the weight at zero frequency) predicts how much of the out-of-focus light the
 * notch removes, a pattern beyond the cutoff (TIRF-SIM) gets a warning that says why, and the
 * in-focus light keeps the transfer it has without attenuation whatever the pattern.
 */
class AttenuationOverlapTest {
    private static final int SIZE = 128, N2 = 2 * SIZE, BORDER = 12;
    private static final FilterSettings ON = FilterSettings.builder().attenuation(true).build();

    private static SimulationSettings.Builder water60x(double kFraction, long seed) {
        return SimulationSettings.preset("water60x").kFractionOfCutoff(kFraction).size(SIZE).peakPhotons(3000).seed(seed);
    }

    private static float[] recon(SimulatedStack s, FilterSettings f) {
        return ReconstructionPlan.create(SIZE, SIZE, s.optics(), s.parameters(), f).reconstruct(s.frame(0), s.cameraOffset());
    }

    @Test
    void aPatternBeyondTheCutoffIsWarnedAndTheWater60xPatternIsNot() {
        for (long seed = 1; seed <= 3; seed++) {
            SimulatedStack tirf = Simulator.simulate(SimulationSettings.preset("tirf100x").size(64).seed(seed).build());
            double o = ReconstructionPlan.attenuationOverlap(tirf.optics(), tirf.parameters(), ON);
            String w = ReconstructionPlan.attenuationWarning(tirf.optics(), tirf.parameters(), ON);
            assertEquals(0, o, 1e-9, "shifted bands beyond the cutoff carry nothing at zero frequency");
            assertNotNull(w, "attenuation with a TIRF pattern must be warned");
            assertTrue(w.contains("1.04x the OTF cutoff") && w.contains("do not overlap the notch") && w.contains("without attenuation"), w);
            assertNull(ReconstructionPlan.attenuationWarning(tirf.optics(), tirf.parameters(), FilterSettings.DEFAULT), "no attenuation, no warning");

            SimulatedStack water = Simulator.simulate(SimulationSettings.preset("water60x").size(64).seed(seed).build());
            for (FilterScheme sc : new FilterScheme[] {FilterScheme.WIENER, FilterScheme.RL_WIENER}) {
                FilterSettings f = FilterSettings.builder().scheme(sc).attenuation(true).build();
                double ow = ReconstructionPlan.attenuationOverlap(water.optics(), water.parameters(), f);
                System.out.printf("seed %d %s: attenuation overlap TIRF %.3f, 60X water (0.67x) %.3f%n", seed, sc.label(), o, ow);
                // Measured 0.934 (Wiener out) and 0.976 (RL in + Wiener out).
                assertTrue(ow > 0.9, sc.label() + ": overlap " + ow);
                assertNull(ReconstructionPlan.attenuationWarning(water.optics(), water.parameters(), f));
            }
        }
    }

    /**
     * The overlap predicts the share of the out-of-focus light the notch removes: the layer kept
     * with attenuation, as a fraction of the layer kept without, against 1 - overlap, for patterns
     * from well inside the OTF to just inside the cutoff (measured differences up to 0.06).
     */
    @Test
    void theOverlapPredictsTheOutOfFocusLightTheNotchRemoves() {
        for (double kf : new double[] {0.67, 0.85, 0.95}) {
            for (long seed = 1; seed <= 2; seed++) {
                SimulationSettings.Builder b = water60x(kf, seed);
                SimulatedStack thin = Simulator.simulate(b.build());
                SimulatedStack thick = Simulator.simulate(b.outOfFocus(3, 1500).build());
                float[] offThin = recon(thin, FilterSettings.DEFAULT), onThin = recon(thin, ON);
                double kept = AttenuationFixtures.layerKept(recon(thick, ON), onThin, thin, thick)
                        / AttenuationFixtures.layerKept(recon(thick, FilterSettings.DEFAULT), offThin, thin, thick);
                double overlap = ReconstructionPlan.attenuationOverlap(thin.optics(), thin.parameters(), ON);
                System.out.printf("k %.2f x cutoff, seed %d: overlap %.3f, layer kept with / without attenuation %.3f%n", kf, seed, overlap, kept);
                assertEquals(1 - overlap, kept, 0.1, "k " + kf + " x cutoff seed " + seed);
            }
        }
    }

    /**
     * With the pattern beyond the cutoff the notch has nothing to take the low frequencies from:
     * the in-focus mean against the structure must not drop (it lost 14.3 % when w^2 acted on
     * the notched denominator), and the result stays that of the run without attenuation.
     */
    @Test
    void aPatternBeyondTheCutoffKeepsTheInFocusMean() {
        for (long seed = 1; seed <= 2; seed++) {
            SimulatedStack s = Simulator.simulate(SimulationSettings.preset("tirf100x").size(SIZE).peakPhotons(3000).seed(seed).build());
            for (FilterScheme sc : new FilterScheme[] {FilterScheme.WIENER, FilterScheme.RL_WIENER}) {
                FilterSettings off = FilterSettings.builder().scheme(sc).build();
                double loss = AttenuationFixtures.meanLoss(recon(s, off.toBuilder().attenuation(true).build()), recon(s, off), N2, BORDER);
                System.out.printf("TIRF 1.04x, seed %d, %s: in-focus mean lost with attenuation %.2f %%%n", seed, sc.label(), 100 * loss);
                // Measured below 0.1 %.
                assertEquals(0, loss, 0.01, sc.label() + " seed " + seed);
            }
        }
    }
}
