package org.lagsim.check;

import org.junit.jupiter.api.Test;
import org.lagsim.layout.RawLayout;
import org.lagsim.layout.RawOrder;
import org.lagsim.model.SimFrame;
import org.lagsim.recon.Background;
import org.lagsim.simulate.SimulatedStack;
import org.lagsim.simulate.Simulator;

import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * Laser flicker (random per-plane brightness, left after the decay is removed) and the difference between the
 * angles' widefield images (NRMSE) are measured, not only reported: injected into simulated data over seeds.
 */
class FlickerAndAngleDifferenceTest {

    /** The intensity profile of a 3-frame stack whose planes' signal (above the background) is scaled by 1 + sigma x N(0, 1). */
    private static IntensityProfile withFlicker(long seed, double sigma) {
        SimulatedStack s = Simulator.simulate(CheckFixtures.tirf(128, seed).frames(3).build());
        double bg = Background.estimate(s.frame(0));
        int planes = s.planesPerFrame();
        Random rnd = new Random(seed * 31 + 7);
        double[] gain = new double[planes * s.nFrames()];
        for (int i = 0; i < gain.length; i++) gain[i] = 1 + sigma * rnd.nextGaussian();
        RawLayout layout = RawLayout.of(1, planes * s.nFrames(), 1, s.nAngles(), 3, RawOrder.PHASES_FASTEST);
        return IntensityProfile.measure(layout, 0, (c, z, t) -> {
            SimFrame f = s.frame(z);
            float[][] out = new float[f.nPlanes()][];
            for (int p = 0; p < out.length; p++) {
                float[] in = f.plane(p);
                float[] o = new float[in.length];
                double g = gain[z * planes + p];
                for (int i = 0; i < in.length; i++) o[i] = (float) (bg + (in[i] - bg) * g);
                out[p] = o;
            }
            return SimFrame.of(f.width(), f.height(), f.nAngles(), f.nPhases(), out);
        }, bg);
    }

    @Test
    void injectedFlickerIsMeasuredAndAStillLaserReadsNearZero() {
        for (long seed = 1; seed <= 3; seed++) {
            double still = withFlicker(seed, 0).flicker();
            double two = withFlicker(seed, 0.02).flicker();
            double five = withFlicker(seed, 0.05).flicker();
            // Measured (seeds 1-3): 0.0010-0.0015 without flicker, 0.0176-0.0217 at 2 %, 0.044-0.054 at 5 %.
            assertTrue(still < 0.0025, "seed " + seed + ": no flicker reads " + still);
            // 27 planes, 10 fitted values: the sample rms of 17 residual degrees of freedom scatters by about 17 %.
            assertEquals(0.02, two, 0.006, "seed " + seed + ": 2 % flicker");
            assertEquals(0.05, five, 0.012, "seed " + seed + ": 5 % flicker");
            assertTrue(five > two && two > still, "seed " + seed + ": " + still + " " + two + " " + five);
        }
    }

    @Test
    void angleWidefieldsThatDifferRaiseTheNrmse() {
        for (long seed = 1; seed <= 3; seed++) {
            double still = CheckFixtures.check(CheckFixtures.tirf(128, seed)).motion().angleNrmse();
            // 0.5 px per raw plane: the three angles' widefield images lie 1.5 px apart.
            double moved = CheckFixtures.check(CheckFixtures.tirf(128, seed).driftPerPlane(0.5 * 65)).motion().angleNrmse();
            // Measured (seeds 1-3): 0 for a still sample (the noise the model expects is taken out), 1.19-1.49 moved.
            assertTrue(still < 0.01, "seed " + seed + ": a still sample reads " + still);
            assertTrue(moved > 0.8, "seed " + seed + ": still " + still + ", moved " + moved);
        }
    }
}
