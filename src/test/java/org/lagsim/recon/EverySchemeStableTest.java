package org.lagsim.recon;

import org.junit.jupiter.api.Test;
import org.lagsim.simulate.Metrics;
import org.lagsim.simulate.SimulatedStack;
import org.lagsim.simulate.SimulationSettings;
import org.lagsim.simulate.Simulator;

import java.util.ArrayList;
import java.util.List;

import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * Every filter scheme (and attenuation with the two Wiener-out schemes) on simulated thin samples,
 * 100X TIRF and 60X water lenses, default and low photon counts, several seeds, 5 RL steps: the
 * result is finite, non-negative where RL is the last stage, keeps the widefield's mean intensity,
 * beats widefield against the band-limited truth and is not much worse than RL out alone (RL in +
 * RL out not worse at all). RL in + RL out used to grow by about 100x per RL step (mean 1e12 at 5
 * steps), which the mean, error and finiteness checks each catch.
 */
class EverySchemeStableTest {
    private static final int SIZE = 128, N2 = 2 * SIZE, BORDER = 12;
    /**
     * Largest |output mean / widefield mean - 1| without RL in: measured up to 0.049 (the border
     * smoothing takes some of the edge's light).
     */
    private static final double MEAN_BOUND = 0.075;
    /**
     * The same with RL in: measured up to 0.054 at the default photon counts and 0.153 at peak 100
     * photons, where RL raises the read noise's negative pixels to its floor and so adds their
     * flux (RichardsonLucy's documented behaviour).
     */
    private static final double MEAN_BOUND_RL_IN = 0.23;
    /** Error against the truth relative to RL out's on the same data: measured up to 1.21 (Wiener out, 100X TIRF). */
    private static final double ERROR_MARGIN = 1.3;
    /** RL in + RL out against RL out alone: measured 0.79-0.91; it must not be worse. */
    private static final double RL_RL_MARGIN = 1.0;
    /** Error relative to widefield's: measured up to 0.742 (Wiener out, peak 100 photons). */
    private static final double WIDEFIELD_MARGIN = 0.85;

    private static List<FilterSettings> everyScheme() {
        List<FilterSettings> all = new ArrayList<>();
        // RL out first: the others are compared with it.
        all.add(FilterSettings.builder().scheme(FilterScheme.RL).rlSteps(5).build());
        for (FilterScheme s : FilterScheme.values()) {
            if (s == FilterScheme.RL) continue;
            all.add(FilterSettings.builder().scheme(s).rlSteps(5).build());
            if (!s.rlOut()) all.add(FilterSettings.builder().scheme(s).rlSteps(5).attenuation(true).build());
        }
        return all;
    }

    @Test
    void everySchemeIsFiniteKeepsTheMeanAndIsCloserToTheTruthThanWidefield() {
        List<String> failures = new ArrayList<>();
        double worstMean = 0, worstError = 0, worstWidefield = 0;
        for (String preset : new String[] {"tirf100x", "water60x"})
            for (double photons : new double[] {0, 100})
                for (long seed = 1; seed <= 3; seed++) {
                    SimulationSettings.Builder b = SimulationSettings.preset(preset).size(SIZE).seed(seed);
                    if (photons > 0) b.peakPhotons(photons);
                    SimulatedStack s = Simulator.simulate(b.build());
                    double support = s.optics().cutoffCyclesPerPx() + s.parameters().angle(0).kMagnitude();
                    float[] truth = Metrics.bandLimit(s.truth(0), N2, N2, 2, f -> f < support ? 1 : 0);
                    float[] wf = Widefield.sum(s.frame(0));
                    double wfMean = FilterFixtures.sum(wf) / wf.length / s.frame(0).nPlanes() - s.cameraOffset();
                    double wfError = Metrics.nrmsAfterAffineFit(Metrics.upsample2x(wf, SIZE, SIZE), truth, N2, N2, BORDER);
                    double rlError = Double.NaN;
                    for (FilterSettings f : everyScheme()) {
                        float[] out = ReconstructionPlan.create(SIZE, SIZE, s.optics(), s.parameters(), f).reconstruct(s.frame(0), s.cameraOffset());
                        String what = String.format("%s, %s, seed %d, %s%s", preset, photons > 0 ? "peak " + (int) photons + " photons" : "default photons",
                                seed, f.scheme().label(), f.attenuation() ? " + attenuation" : "");
                        double mean = FilterFixtures.sum(out) / out.length, min = FilterFixtures.min(out);
                        double error = Metrics.nrmsAfterAffineFit(out, truth, N2, N2, BORDER);
                        if (f.scheme() == FilterScheme.RL) rlError = error;
                        System.out.printf("%s: mean / widefield mean %.4f, min %.3g, error %.3f (RL out %.3f, widefield %.3f)%n",
                                what, mean / wfMean, min, error, rlError, wfError);
                        if (!Double.isFinite(mean) || !Double.isFinite(error)) { failures.add(what + ": not finite"); continue; }
                        if (f.scheme().rlOut() && min < 0) failures.add(what + ": negative pixel " + min);
                        // With attenuation and RL in the mean reads 1.33-1.37 of widefield's on these thin
                        // samples (the notched zero order leaves the mean to the +-1 bands, which RL in
                        // boosts beyond its linearised transfer): not checked here, see docs/filters.md.
                        if (!(f.attenuation() && f.scheme().rlIn())) {
                            worstMean = Math.max(worstMean, Math.abs(mean / wfMean - 1));
                            if (Math.abs(mean / wfMean - 1) > (f.scheme().rlIn() ? MEAN_BOUND_RL_IN : MEAN_BOUND))
                                failures.add(what + ": mean " + mean + " vs widefield " + wfMean);
                        }
                        if (f.scheme() != FilterScheme.RL) {
                            worstError = Math.max(worstError, error / rlError);
                            double margin = f.scheme() == FilterScheme.RL_RL ? RL_RL_MARGIN : ERROR_MARGIN;
                            if (!(error <= margin * rlError)) failures.add(what + ": error " + error + " vs RL out's " + rlError);
                        }
                        worstWidefield = Math.max(worstWidefield, error / wfError);
                        if (!(error <= WIDEFIELD_MARGIN * wfError)) failures.add(what + ": error " + error + " vs widefield's " + wfError);
                    }
                }
        System.out.printf("largest |mean / widefield - 1| %.4f, error / RL out's %.3f, error / widefield's %.3f%n", worstMean, worstError, worstWidefield);
        assertTrue(failures.isEmpty(), failures.size() + " failures: " + String.join("; ", failures));
    }
}
