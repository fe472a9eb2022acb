package org.lagsim.recon;

import org.lagsim.simulate.Metrics;
import org.lagsim.simulate.SimulatedStack;
import org.lagsim.simulate.SimulationSettings;
import org.lagsim.simulate.Simulator;

/** Temporary: is RL in + attenuation's noise-free error a shifted-band scale error? */
public final class GainStudy {
    public static void main(String[] args) {
        int N2 = 256;
        for (long seed = 1; seed <= 2; seed++) {
            SimulatedStack ideal = Simulator.simulate(SimulationSettings.preset("water60x").size(128).peakPhotons(1e6).readNoise(0).seed(seed).build());
            for (FilterScheme sc : new FilterScheme[] {FilterScheme.WIENER, FilterScheme.RL_WIENER}) {
                FilterSettings off = FilterSettings.builder().scheme(sc).build(), on = off.toBuilder().attenuation(true).build();
                float[] ref = AttenuationStudy.recon(ideal, off);
                StringBuilder sb = new StringBuilder(sc.label() + " seed " + seed + ":");
                for (double g : new double[] {0.7, 0.8, 0.9, 1.0, 1.1, 1.25, 1.5}) {
                    ReconstructionPlan.studyGain = g;
                    sb.append(String.format(" g%.2f %.3f", g, Metrics.nrmsAfterAffineFit(AttenuationStudy.recon(ideal, on), ref, N2, N2, 12)));
                }
                ReconstructionPlan.studyGain = 1;
                System.out.println(sb);
            }
        }
    }
}
