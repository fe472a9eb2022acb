package org.lagsim.estimate;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;
import org.lagsim.model.SimFrame;
import org.lagsim.recon.Background;
import org.lagsim.simulate.SimulationSettings;
import org.lagsim.testdata.PatternFreeStacks;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * Pattern-free stacks of every kind are refused (a smaller sample of the calibration that
 * PatternDetectionCalibration runs in full), and the modulation rule makes out-of-range fits failures.
 */
class PatternRefusalTest {

    @ParameterizedTest(name = "{0}")
    @EnumSource(PatternFreeStacks.Kind.class)
    void patternFreeStacksAreRefused(PatternFreeStacks.Kind kind) {
        int angles = 0, falselyFound = 0;
        String[] presets = {"tirf100x", "water60x", "nyquist"};
        int[] sizes = {84, 128};
        for (int i = 0; i < 6; i++) {
            String preset = presets[i % 3];
            SimFrame f = PatternFreeStacks.frame(kind, preset, sizes[i % 2], i < 3 ? 100 : 1000, 500 + i);
            double bg = kind == PatternFreeStacks.Kind.FIXED_PATTERN ? Background.estimate(f) : PatternFreeStacks.OFFSET;
            EstimationResult r = IlluminationEstimator.estimateDetailed(f, SimulationSettings.preset(preset).build().optics(), bg, EstimationSettings.DEFAULT);
            assertFalse(r.allFound(), kind + " " + preset + " stack " + i + " was taken for a pattern");
            assertTrue(r.noPatternMessage().startsWith("no illumination pattern found in angle"), r.noPatternMessage());
            for (int a = 0; a < 3; a++) {
                angles++;
                if (r.found(a)) falselyFound++;
            }
        }
        // The calibration measures about 5 % of single angles over the threshold on pattern-free data.
        assertTrue(falselyFound <= 3, falselyFound + " of " + angles + " angles of pattern-free stacks passed as found");
    }

    /**
     * Two strong angles must not carry a third that has no pattern: the joint score is high, but the
     * third angle's own score where the other two put the pattern is not (the calibration measured
     * 0 of 90 such angles found).
     */
    @ParameterizedTest(name = "{0}")
    @org.junit.jupiter.params.provider.ValueSource(strings = {"tirf100x", "water60x", "nyquist"})
    void anAngleWithoutPatternIsNotFoundOnTheStrengthOfTheOthers(String preset) {
        for (long seed = 1; seed <= 2; seed++) {
            org.lagsim.simulate.SimulatedStack s = org.lagsim.simulate.Simulator.simulate(
                    SimulationSettings.preset(preset).size(128).peakPhotons(1000).modulation(0.8, 0.8, 1e-6).seed(seed).build());
            EstimationResult r = IlluminationEstimator.estimateDetailed(s.frame(0), s.optics(), s.cameraOffset(), EstimationSettings.DEFAULT);
            assertTrue(r.jointScore() >= PatternDecision.THRESHOLD, preset + " seed " + seed + ": joint score " + r.jointScore());
            assertTrue(r.found(0) && r.found(1), preset + " seed " + seed + ": the patterned angles should be found: " + r.noPatternMessage());
            assertFalse(r.found(2), preset + " seed " + seed + ": angle 3 has no pattern but was found (score " + r.score(2) + ")");
            assertTrue(r.noPatternMessage().startsWith("no illumination pattern found in angle 3"), r.noPatternMessage());
        }
    }

    /**
     * The joint score is -log10 of a p-value: on Rayleigh-distributed contrasts of three independent
     * cells (one set, log10 N = 0) it must reach 1 in 10 % and 2 in 1 % of the draws.
     */
    @Test
    void jointScoreIsCalibratedOnPureNoise() {
        java.util.Random rnd = new java.util.Random(42);
        int draws = 200_000, over1 = 0, over2 = 0;
        double[] c = new double[3];
        for (int i = 0; i < draws; i++) {
            for (int a = 0; a < 3; a++) c[a] = Math.sqrt(-4 * Math.log(1 - rnd.nextDouble()) / Math.PI);
            double s = PatternDecision.jointSignificance(c, 0);
            if (s >= 1) over1++;
            if (s >= 2) over2++;
        }
        assertTrue(Math.abs(over1 / (double) draws - 0.1) < 0.005, "P(joint >= 1) = " + over1 / (double) draws);
        assertTrue(Math.abs(over2 / (double) draws - 0.01) < 0.0015, "P(joint >= 2) = " + over2 / (double) draws);
    }

    @Test
    void estimateThrowsWhatTheDetailedResultSays() {
        SimFrame f = PatternFreeStacks.frame(PatternFreeStacks.Kind.WIDEFIELD, "tirf100x", 128, 1000, 7);
        NoPatternFoundException e = assertThrows(NoPatternFoundException.class,
                () -> IlluminationEstimator.estimate(f, SimulationSettings.preset("tirf100x").build().optics(), PatternFreeStacks.OFFSET, EstimationSettings.DEFAULT));
        assertTrue(e.getMessage().startsWith("no illumination pattern found"), e.getMessage());
        assertNotNull(e.result());
        assertFalse(e.result().allFound());
    }

    @Test
    void modulationOutsideTheRangeOfA2BeamPatternIsAFailure() {
        assertNull(PatternDecision.failure(10, 10, 0.8));
        assertNull(PatternDecision.failure(PatternDecision.THRESHOLD, PatternDecision.THRESHOLD, PatternDecision.MAX_MODULATION));
        assertTrue(PatternDecision.failure(10, 10, 1.2).contains("above 1.1"));
        assertTrue(PatternDecision.failure(10, 10, 0.03).contains("below 0.05"));
        assertTrue(PatternDecision.failure(10, 10, Double.NaN).contains("no signal"));
        assertTrue(PatternDecision.failure(PatternDecision.THRESHOLD - 0.1, 10, 0.8).contains("together score"));
        assertTrue(PatternDecision.failure(10, PatternDecision.THRESHOLD - 0.1, 0.8).contains("where the other angles put the pattern"));
    }
}
