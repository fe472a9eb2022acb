package org.lagsim.estimate;

import org.junit.jupiter.api.Test;
import org.lagsim.model.IlluminationParameters;
import org.lagsim.model.SimFrame;
import org.lagsim.simulate.SimulatedStack;
import org.lagsim.simulate.SimulationSettings;
import org.lagsim.simulate.Simulator;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** The out-of-focus measurement against the simulator's out-of-focus fraction (docs/command-line.md, "Simulator physics"). */
class OutOfFocusLightTest {
    private static OutOfFocusLight measure(SimulatedStack s) {
        SimFrame f = s.frame(0);
        IlluminationParameters est = IlluminationEstimator.estimate(f, s.optics(), s.cameraOffset(), EstimationSettings.DEFAULT);
        return OutOfFocusLight.measure(f, s.optics(), s.cameraOffset(), est);
    }

    @Test
    void risesWithTheLayerAndMatchesTheSimulatedFraction() {
        double worst = 0;
        for (double z : new double[] {2, 5, Double.POSITIVE_INFINITY}) {
            for (long seed : new long[] {11, 12}) {
                double previous = Double.NEGATIVE_INFINITY;
                for (double strength : new double[] {0, 0.3, 1, 3}) {
                    SimulationSettings.Builder b = SimulationSettings.preset("water60x").size(seed == 11 ? 128 : 160).seed(seed).peakPhotons(seed == 11 ? 500 : 2000)
                            .sample(seed == 11 ? SimulationSettings.Sample.MIXED : SimulationSettings.Sample.FILAMENTS);
                    if (Double.isInfinite(z)) b.outOfFocus(strength); else b.defocusedLayer(strength, z);
                    SimulatedStack s = Simulator.simulate(b.build());
                    OutOfFocusLight m = measure(s);
                    double sim = s.outOfFocusFraction();
                    System.out.printf("defocus %s um, strength %.1f, seed %d: measured %.3f, simulated %.3f%n", z, strength, seed, m.fraction(), sim);
                    assertTrue(m.measurable(), m.describe());
                    assertTrue(m.fraction() > previous, "rises with the layer's strength: " + m.fraction() + " after " + previous);
                    previous = m.fraction();
                    worst = Math.max(worst, Math.abs(m.fraction() - sim));
                }
            }
        }
        System.out.printf("largest difference from the simulated fraction %.3f%n", worst);
        assertTrue(worst < 0.04, "measured within 0.04 of the simulated fraction (the issue asks 0.1): " + worst);
    }

    @Test
    void neitherTheModulationDepthNorTheCameraOffsetMoveIt() {
        double[] f = new double[3];
        int i = 0;
        for (double[] mo : new double[][] {{0.5, 100}, {0.9, 100}, {0.9, 1000}}) {
            SimulatedStack s = Simulator.simulate(SimulationSettings.preset("water60x").size(128).seed(21).modulation(mo[0]).offset(mo[1])
                    .defocusedLayer(1, 2).build());
            f[i++] = measure(s).fraction();
            System.out.printf("modulation %.1f, camera offset %.0f: measured %.3f, simulated %.3f%n", mo[0], mo[1], f[i - 1], s.outOfFocusFraction());
        }
        assertEquals(f[0], f[1], 0.02, "modulation depth");
        assertEquals(f[1], f[2], 0.005, "camera offset");
    }

    @Test
    void tirfPatternBeyondTheCutoffIsNotMeasurable() {
        SimulatedStack s = Simulator.simulate(SimulationSettings.preset("tirf100x").size(128).seed(3).build());
        OutOfFocusLight m = OutOfFocusLight.measure(s.frame(0), s.optics(), s.cameraOffset(), s.parameters());
        assertFalse(m.measurable());
        assertTrue(m.describe().contains("TIRF"), m.describe());
    }
}
