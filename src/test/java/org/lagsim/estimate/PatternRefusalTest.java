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
