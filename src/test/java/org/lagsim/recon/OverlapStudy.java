package org.lagsim.recon;

import org.lagsim.simulate.SimulatedStack;
import org.lagsim.simulate.SimulationSettings;
import org.lagsim.simulate.Simulator;

import java.util.Locale;

/** Temporary study: in-focus mean loss and haze kept against the pattern frequency / cutoff. */
public final class OverlapStudy {
    static final int SIZE = 128, N2 = 2 * SIZE, B = 12;

    public static void main(String[] args) {
        double[] fr = {0.5, 0.6, 0.67, 0.75, 0.8, 0.85, 0.9, 0.95, 1.0, 1.04};
        String[] optics = args.length > 0 ? args : new String[] {"water60x", "tirf100x"};
        for (String preset : optics)
            for (FilterScheme sc : new FilterScheme[] {FilterScheme.WIENER, FilterScheme.RL_WIENER})
                for (double f : fr) {
                    double[] acc = new double[6];
                    for (long seed = 1; seed <= 3; seed++) {
                        SimulationSettings.Builder b = SimulationSettings.preset(preset).kFractionOfCutoff(f).size(SIZE).peakPhotons(3000).seed(seed);
                        SimulatedStack thin = Simulator.simulate(b.build());
                        SimulatedStack thick = Simulator.simulate(b.outOfFocus(3, 1500).build());
                        if (seed > 100) thick = null;
                        FilterSettings off = FilterSettings.builder().scheme(sc).build(), on = off.toBuilder().attenuation(true).build();
                        float[] tOff = AttenuationStudy.recon(thin, off);
                        float[] tOn = AttenuationStudy.recon(thin, on);
                        acc[0] += meanLoss(tOn, tOff) / 3;
                        acc[1] += AttenuationStudy.haze(AttenuationStudy.recon(thick, on), tOn, thin, thick) / 3;
                        acc[3] += ReconstructionPlan.attenuationOverlap(thin.optics(), thin.parameters(), on) / 3;
                        acc[2] += AttenuationStudy.haze(AttenuationStudy.recon(thick, off), tOff, thin, thick) / 3;
                    }
                    System.out.printf(Locale.ROOT, "%-9s %-18s k/cutoff %.2f: overlap %.3f | mean loss %5.1f %% | haze kept %.3f of %.3f without attenuation: ratio %.3f%n",
                            preset, sc.label(), f, acc[3], 100 * acc[0], acc[1], acc[2], acc[1] / acc[2]);
                }
    }

    /** 1 - (mean ratio) / (structure gain) of an attenuated reconstruction against the unattenuated one. */
    static double meanLoss(float[] on, float[] off) {
        double mOn = 0, mOff = 0, n = 0;
        for (int y = B; y < N2 - B; y++)
            for (int x = B; x < N2 - B; x++) { mOn += on[y * N2 + x]; mOff += off[y * N2 + x]; n++; }
        mOn /= n;
        mOff /= n;
        double sxy = 0, sxx = 0;
        for (int y = B; y < N2 - B; y++)
            for (int x = B; x < N2 - B; x++) {
                double a = on[y * N2 + x] - mOn, c = off[y * N2 + x] - mOff;
                sxy += a * c;
                sxx += c * c;
            }
        double gain = sxy / sxx;
        return 1 - (mOn / mOff) / gain;
    }
}
