package org.lagsim.recon;

import org.junit.jupiter.api.Test;
import org.lagsim.model.AngleParameters;
import org.lagsim.simulate.SimulatedStack;
import org.lagsim.simulate.SimulationSettings;
import org.lagsim.simulate.Simulator;

import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The 2-beam pattern's fringes reach through the whole depth, so a defocused layer is modulated
 * too, with the contrast of the defocused OTF at the pattern frequency: its light is in the
 * shifted bands as well, close to their own origins, and lands around +-k of each angle in the
 * combined spectrum. OTF attenuation notches every band around its own origin; this test measures
 * the layer's light around +-k with and without attenuation, so dropping the shifted bands'
 * notches (keeping only the zero order's) fails it.
 */
class ShiftedBandNotchTest {
    private static final int SIZE = 128, N2 = 2 * SIZE;
    /**
     * Largest share of the layer's light around +-k that attenuation may keep: measured 0.09-0.22
     * (Wiener out) and 0.12-0.16 (RL in + Wiener out) for layers 3x at 1 and 2 um, seeds 1-2; with
     * the shifted bands' notches removed it is 1.00, the same as without attenuation.
     */
    private static final double BOUND = 0.33;

    /** Spectral energy of the layer's share (thick minus thin result) within the notch's half width of +-k of every angle. */
    private static double layerNearK(SimulatedStack thick, SimulatedStack thin, FilterSettings f) {
        float[] a = recon(thick, f), b = recon(thin, f);
        float[] d = new float[a.length];
        for (int i = 0; i < d.length; i++) d[i] = a[i] - b[i];
        double[][] centres = new double[thick.nAngles()][];
        for (int i = 0; i < centres.length; i++) {
            AngleParameters ap = thick.parameters().angle(i);
            centres[i] = new double[] {ap.kx() * SIZE, ap.ky() * SIZE};
        }
        // FWHM / 2 in 1/um to cycles per raw px, to bins of the 2x grid (f cycles/px sits at bin f SIZE).
        double radius = f.attFwhm() / 2 * thick.optics().pixelNm() / 1000 * SIZE;
        return FilterFixtures.spectralEnergyNear(d, N2, centres, radius);
    }

    private static float[] recon(SimulatedStack s, FilterSettings f) {
        return ReconstructionPlan.create(SIZE, SIZE, s.optics(), s.parameters(), f).reconstruct(s.frame(0), s.cameraOffset());
    }

    @Test
    void theShiftedBandsNotchesRemoveTheDefocusedLayersFringes() {
        for (FilterScheme sc : new FilterScheme[] {FilterScheme.WIENER, FilterScheme.RL_WIENER}) {
            FilterSettings off = FilterSettings.builder().scheme(sc).build(), on = off.toBuilder().attenuation(true).build();
            for (double depth : new double[] {1, 2}) {
                for (long seed = 1; seed <= 2; seed++) {
                    SimulationSettings.Builder b = SimulationSettings.preset("water60x").size(SIZE).peakPhotons(1e5).readNoise(0).seed(seed);
                    SimulatedStack thin = Simulator.simulate(b.build());
                    SimulatedStack thick = Simulator.simulate(b.defocusedLayer(3, depth).build());
                    double without = layerNearK(thick, thin, off), with = layerNearK(thick, thin, on);
                    System.out.printf("%s, layer 3x at %.0f um, seed %d: layer energy near +-k with attenuation %.4g, without %.4g (ratio %.3f)%n",
                            sc.label(), depth, seed, with, without, with / without);
                    assertTrue(with < BOUND * without, sc.label() + ", layer at " + depth + " um, seed " + seed + ": attenuation kept "
                            + with / without + " of the layer's light around +-k");
                }
            }
        }
    }
}
