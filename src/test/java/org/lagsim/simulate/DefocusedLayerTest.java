package org.lagsim.simulate;

import org.junit.jupiter.api.Test;
import org.lagsim.model.AngleParameters;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** The defocused layers of the simulator: light, fringe contrast set by the defocused OTF, and no change without them. */
class DefocusedLayerTest {
    /**
     * Fringe contrast of the layer's light in the planes of one angle: the +1 band separated from
     * the three phases, demodulated and summed over the field, over the zero order's sum, divided by
     * what in-focus light would give ((m/2) and the camera pixel's sinc at k): the transfer at |k|.
     */
    static double layerTransferAtK(SimulatedStack s, int angle) {
        AngleParameters a = s.parameters().angle(angle);
        int w = s.width(), h = s.height();
        double zero = 0, re = 0, im = 0;
        for (int n = 0; n < 3; n++) {
            float[] p = s.outOfFocusPlane(3 * angle + n);
            double ph = a.phase(n);
            for (int y = 0; y < h; y++)
                for (int x = 0; x < w; x++) {
                    double v = p[y * w + x] / 3.0;
                    double t = -2 * Math.PI * (a.kx() * x + a.ky() * y) - ph;
                    zero += v;
                    re += v * Math.cos(t);
                    im += v * Math.sin(t);
                }
        }
        double sinc = sinc(a.kx()) * sinc(a.ky());
        return Math.hypot(re, im) / zero / (a.modulation() / 2) / sinc;
    }

    private static double sinc(double f) { return f == 0 ? 1 : Math.sin(Math.PI * f) / (Math.PI * f); }

    @Test
    void layerFringesHaveTheDefocusedOtfsContrast() {
        double cutoff = SimulationSettings.preset("water60x").build().optics().cutoffCyclesPerPx();
        for (double z : new double[] {0, 0.2, 0.4, 1.0}) {
            for (long seed : new long[] {3, 4}) {
                SimulatedStack s = Simulator.simulate(SimulationSettings.preset("water60x").size(128).defocusedLayer(1, z).seed(seed).build());
                for (int a = 0; a < 3; a++) {
                    double r = s.parameters().angle(a).kMagnitude() / cutoff;
                    double expected = new DefocusOtf(1.2, 1.333, 600, 1000 * z).at(r);
                    double measured = layerTransferAtK(s, a);
                    System.out.printf("defocus %.1f um seed %d angle %d: layer transfer at k %.4f, defocused OTF %.4f%n", z, seed, a, measured, expected);
                    assertEquals(Math.abs(expected), measured, 0.005, "defocus " + z + " um");
                }
            }
        }
    }

    @Test
    void layersCarryTheirStrengthAndAddUp() {
        SimulatedStack s = Simulator.simulate(SimulationSettings.preset("water60x").size(96).defocusedLayer(0.5, 2).defocusedLayer(1.5, 5)
                .outOfFocus(1).seed(8).build());
        double oof = 0, in = 0;
        for (float v : s.outOfFocusRaw()) oof += v;
        for (float v : s.inFocusWidefieldRaw()) in += v;
        assertEquals(3, oof / in, 1e-3);
        // Deep layers keep no fringes: the simulated fraction is all of their light.
        assertEquals(3.0 / 4, s.outOfFocusFraction(), 0.01);
        float[] mean = new float[96 * 96];
        for (int n = 0; n < 3; n++) {
            float[] p = s.outOfFocusPlane(n);
            for (int i = 0; i < mean.length; i++) mean[i] += p[i] / 3;
        }
        float[] avg = s.outOfFocusRaw();
        for (int i = 0; i < avg.length; i++) assertEquals(avg[i], mean[i], 1e-3 * Math.abs(avg[i]) + 1e-3);
    }

    @Test
    void withoutLayersTheStackIsUnchangedAndLayersDoNotDisturbTheRest() {
        SimulationSettings plain = SimulationSettings.preset("water60x").size(64).seed(5).build();
        SimulatedStack a = Simulator.simulate(plain);
        SimulatedStack b = Simulator.simulate(plain.toBuilder().defocusedLayer(0, 2).build());
        for (int p = 0; p < 9; p++) assertArrayEquals(a.rawPlanes()[p], b.rawPlanes()[p]);
        SimulatedStack c = Simulator.simulate(plain.toBuilder().defocusedLayer(1, 2).build());
        assertArrayEquals(a.truth(0), c.truth(0), "the in-focus object does not depend on the layers");
        assertEquals(a.parameters().angle(0).kx(), c.parameters().angle(0).kx(), 0);
    }
}
