package org.lagsim.estimate;

import org.junit.jupiter.api.Test;
import org.lagsim.simulate.SimulatedStack;
import org.lagsim.simulate.SimulationSettings;
import org.lagsim.simulate.Simulator;

import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** An angle found while no other angle is: nothing independent confirms its peak, so it is refused. */
class LoneAngleTest {

    @Test
    void theRuleRefusesOnlyALoneFoundAngle() {
        String[] one = {null, "not found", "not found"};
        PatternDecision.unconfirmed(one);
        assertNotNull(one[0]);
        assertTrue(one[0].startsWith("no other angle confirms"), one[0]);
        String[] two = {null, null, "not found"};
        PatternDecision.unconfirmed(two);
        assertNull(two[0]);
        assertNull(two[1]);
        String[] single = {null};
        PatternDecision.unconfirmed(single);
        assertNull(single[0], "a one-angle acquisition has no other angle to confirm it");
    }

    /** A pattern in angle 1 only (angles 2 and 3 widefield): the stack is refused, angle 1 included. */
    @Test
    void aPatternInOneAngleOnlyIsRefused() {
        for (long seed = 1; seed <= 3; seed++) {
            SimulatedStack s = Simulator.simulate(SimulationSettings.preset("water60x").size(128).peakPhotons(2000).modulation(0.8, 0.001, 0.001).seed(seed).build());
            EstimationResult r = IlluminationEstimator.estimateDetailed(s.frame(0), s.optics(), s.cameraOffset(), EstimationSettings.DEFAULT);
            assertFalse(r.allFound(), "seed " + seed);
            for (int a = 0; a < 3; a++) assertFalse(r.found(a), "seed " + seed + ", angle " + (a + 1) + " found");
            assertTrue(r.noPatternMessage().contains("angle 1"), r.noPatternMessage());
        }
    }
}
