package org.lagsim.estimate;

import org.lagsim.simulate.SimulatedStack;
import org.lagsim.simulate.SimulationSettings;
import org.lagsim.simulate.Simulator;

import java.util.Arrays;
import java.util.Locale;

/** Scratch survey (not a test): detection and k bias over seeds. args: preset size photons modulation seeds */
public final class EstimationSurvey {
    public static void main(String[] args) {
        String preset = args[0];
        int size = Integer.parseInt(args[1]);
        double photons = Double.parseDouble(args[2]), mod = Double.parseDouble(args[3]);
        int seeds = Integer.parseInt(args[4]);
        boolean verbose = args.length > 5;
        int found = 0, right = 0;
        double[] rel = new double[3 * seeds], dk = new double[3 * seeds];
        for (int i = 0; i < seeds; i++) {
            SimulatedStack s = Simulator.simulate(SimulationSettings.preset(preset).size(size).peakPhotons(photons).modulation(mod).seed(100 + i).build());
            EstimationResult e = IlluminationEstimator.estimateDetailed(s.frame(0), s.optics(), s.cameraOffset(), EstimationSettings.DEFAULT);
            boolean ok = true;
            StringBuilder line = new StringBuilder();
            for (int a = 0; a < 3; a++) {
                double tk = s.parameters().angle(a).kMagnitude(), ek = e.parameters().angle(a).kMagnitude();
                double b = PatternDetectionCalibration.kErrorBins(s, e, a);
                rel[3 * i + a] = ek / tk - 1;
                dk[3 * i + a] = b;
                ok &= b < 0.5;
                line.append(String.format(Locale.ROOT, " [c %.2f s %.2f %s dk %.3f m %.3f]", e.peakContrast(a), e.score(a), e.found(a) ? "F" : "-", b, e.measuredModulation(a)));
            }
            if (e.allFound()) found++;
            if (e.allFound() && ok) right++;
            if (verbose) System.out.println("seed " + i + String.format(Locale.ROOT, " joint %.2f", e.jointScore()) + line);
        }
        double[] r = rel.clone();
        Arrays.sort(r);
        double mean = Arrays.stream(rel).average().orElse(0);
        System.out.printf(Locale.ROOT, "%s %d px %.0f ph m %.2f: found %d/%d right %d; |k| rel bias mean %.2e median %.2e; dk p50 %.4f p95 %.4f max %.4f%n",
                preset, size, photons, mod, found, seeds, right, mean, r[r.length / 2],
                EstimatorAccuracyTest.percentile(dk, 0.5), EstimatorAccuracyTest.percentile(dk, 0.95), EstimatorAccuracyTest.percentile(dk, 1));
    }
}
