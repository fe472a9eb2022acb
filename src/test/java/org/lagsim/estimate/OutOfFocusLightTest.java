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

    /** The simulated counterpart of fraction(): the noise-free out-of-focus light above its floor (OutOfFocusLight.aboveFloorOf). */
    static double simulatedAboveFloor(SimulatedStack st) { return OutOfFocusCalibration.simulatedAboveFloor(st); }

    @Test
    void risesWithTheLayerAndMatchesTheSimulatedFractions() {
        double worstFlux = 0, worstFloor = 0;
        for (double z : new double[] {2, 5, Double.POSITIVE_INFINITY}) {
            for (long seed : new long[] {11, 12}) {
                double previous = Double.NEGATIVE_INFINITY, previousFlux = Double.NEGATIVE_INFINITY;
                for (double strength : new double[] {0, 0.3, 1, 3}) {
                    SimulationSettings.Builder b = SimulationSettings.preset("water60x").size(seed == 11 ? 128 : 160).seed(seed).peakPhotons(seed == 11 ? 500 : 2000)
                            .sample(seed == 11 ? SimulationSettings.Sample.MIXED : SimulationSettings.Sample.FILAMENTS);
                    if (Double.isInfinite(z)) b.outOfFocus(strength); else b.defocusedLayer(strength, z);
                    SimulatedStack s = Simulator.simulate(b.build());
                    OutOfFocusLight m = measure(s);
                    double sim = s.outOfFocusFraction(), simFloor = simulatedAboveFloor(s);
                    System.out.printf("defocus %s um, strength %.1f, seed %d: flux fraction %.3f (simulated %.3f), above the floor %.3f (simulated %.3f)%n",
                            z, strength, seed, m.fluxFraction(), sim, m.fraction(), simFloor);
                    assertTrue(m.measurable(), m.describe());
                    assertTrue(m.fluxFraction() > previousFlux, "rises with the layer's strength: " + m.fluxFraction() + " after " + previousFlux);
                    assertTrue(m.fraction() >= previous - 0.01, "does not fall with the layer's strength: " + m.fraction() + " after " + previous);
                    previous = m.fraction();
                    previousFlux = m.fluxFraction();
                    worstFlux = Math.max(worstFlux, Math.abs(m.fluxFraction() - sim));
                    worstFloor = Math.max(worstFloor, Math.abs(m.fraction() - simFloor));
                }
            }
        }
        System.out.printf("largest difference from the simulated fractions: flux %.3f, above the floor %.3f%n", worstFlux, worstFloor);
        assertTrue(worstFlux < 0.04, "flux fraction within 0.04 of the simulated one (the issue asks 0.1): " + worstFlux);
        assertTrue(worstFloor < 0.1, "fraction above the floor within 0.1 of the simulated one: " + worstFloor);
    }

    @Test
    void theCameraOffsetAndTheModulationDepthDoNotMoveIt() {
        double[] f = new double[3];
        int i = 0;
        for (double[] mo : new double[][] {{0.5, 100}, {0.9, 100}, {0.9, 1000}}) {
            SimulatedStack s = Simulator.simulate(SimulationSettings.preset("water60x").size(128).seed(21).modulation(mo[0]).offset(mo[1])
                    .defocusedLayer(1, 2).build());
            SimFrame fr = s.frame(0);
            IlluminationParameters est = IlluminationEstimator.estimate(fr, s.optics(), s.cameraOffset(), EstimationSettings.DEFAULT);
            f[i++] = OutOfFocusLight.measure(fr, s.optics(), s.cameraOffset(), est).fraction();
            // A wrong offset (5 ADU, a few percent of the signal) changes the flux fraction but not the fraction above the floor.
            OutOfFocusLight wrong = OutOfFocusLight.measure(fr, s.optics(), s.cameraOffset() - 5, est);
            System.out.printf("modulation %.1f, camera offset %.0f: above the floor %.4f (offset 5 ADU low %.4f), flux fraction %.3f (offset low %.3f)%n",
                    mo[0], mo[1], f[i - 1], wrong.fraction(), OutOfFocusLight.measure(fr, s.optics(), s.cameraOffset(), est).fluxFraction(), wrong.fluxFraction());
            assertEquals(f[i - 1], wrong.fraction(), 0.002, "a wrong camera offset");
        }
        assertEquals(f[0], f[1], 0.03, "modulation depth");
        assertEquals(f[1], f[2], 0.002, "camera offset");
    }

    @Test
    void tirfPatternBeyondTheCutoffIsNotMeasurable() {
        SimulatedStack s = Simulator.simulate(SimulationSettings.preset("tirf100x").size(128).seed(3).build());
        OutOfFocusLight m = OutOfFocusLight.measure(s.frame(0), s.optics(), s.cameraOffset(), s.parameters());
        assertFalse(m.measurable());
        assertTrue(m.describe().contains("TIRF"), m.describe());
    }
}
