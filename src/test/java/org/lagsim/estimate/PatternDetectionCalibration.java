package org.lagsim.estimate;

import org.lagsim.model.SimFrame;
import org.lagsim.recon.Background;
import org.lagsim.simulate.SimulatedStack;
import org.lagsim.simulate.SimulationSettings;
import org.lagsim.simulate.Simulator;
import org.lagsim.testdata.PatternFreeStacks;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * Calibration of PatternDecision.THRESHOLD: the detection scores of the peaks the estimator picks
 * on pattern-free stacks (every PatternFreeStacks kind, three presets, 84-512 px, 30-2000 photons)
 * and on patterned ones (low photon counts and low modulation), and the resulting false-positive
 * rate (pattern-free stacks with every angle "found") and detection rate (patterned stacks with
 * every angle found and right). Prints the table quoted in docs/reconstruction.md; run it with
 * scripts/calibrate-detection.sh [samples per condition].
 */
public final class PatternDetectionCalibration {
    /** What one condition gave. */
    static final class Rates {
        final String condition;
        final List<Double> angleScores = new ArrayList<>();
        final List<Double> jointScores = new ArrayList<>();
        int stacks, accepted, anglesFound, right, unpatternedAngles, unpatternedFound;

        Rates(String condition) { this.condition = condition; }

        void add(EstimationResult e) {
            stacks++;
            jointScores.add(e.jointScore());
            if (e.allFound()) accepted++;
            for (int a = 0; a < e.nAngles(); a++) {
                angleScores.add(e.score(a));
                if (e.found(a)) anglesFound++;
            }
        }

        void merge(Rates o) {
            stacks += o.stacks;
            accepted += o.accepted;
            anglesFound += o.anglesFound;
            right += o.right;
            unpatternedAngles += o.unpatternedAngles;
            unpatternedFound += o.unpatternedFound;
            angleScores.addAll(o.angleScores);
            jointScores.addAll(o.jointScores);
        }

        static double percentile(List<Double> v, double p) {
            double[] s = v.stream().mapToDouble(Double::doubleValue).sorted().toArray();
            return s.length == 0 ? Double.NaN : s[Math.min(s.length - 1, (int) Math.floor(p * s.length))];
        }

        String row() {
            return String.format(Locale.ROOT, "| %s | %d | %.1f | %.1f | %.1f | %.1f | %.1f %% | %.1f %% |", condition, stacks, percentile(jointScores, 0.5),
                    percentile(jointScores, 0.95), percentile(jointScores, 1), percentile(angleScores, 0.95),
                    100.0 * anglesFound / angleScores.size(), 100.0 * accepted / stacks);
        }
    }

    private PatternDetectionCalibration() {}

    static Rates patternFree(PatternFreeStacks.Kind kind, String preset, int size, double photons, int samples, long seed0) {
        Rates r = new Rates(String.format(Locale.ROOT, "%s, %s, %d px, %.0f photons", kind.name().toLowerCase(Locale.ROOT).replace('_', ' '), preset, size, photons));
        for (int i = 0; i < samples; i++) {
            SimFrame f = PatternFreeStacks.frame(kind, preset, size, photons, seed0 + i);
            double bg = kind == PatternFreeStacks.Kind.FIXED_PATTERN ? Background.estimate(f) : PatternFreeStacks.OFFSET;
            EstimationResult e = IlluminationEstimator.estimateDetailed(f, SimulationSettings.preset(preset).build().optics(), bg, EstimationSettings.DEFAULT);
            r.add(e);
        }
        return r;
    }

    static Rates patterned(String preset, int size, double photons, double modulation, int samples, long seed0) {
        Rates r = new Rates(String.format(Locale.ROOT, "pattern m = %.2f, %s, %d px, %.0f photons", modulation, preset, size, photons));
        for (int i = 0; i < samples; i++) {
            SimulatedStack s = Simulator.simulate(SimulationSettings.preset(preset).size(size).peakPhotons(photons).modulation(modulation).seed(seed0 + i).build());
            EstimationResult e = IlluminationEstimator.estimateDetailed(s.frame(0), s.optics(), s.cameraOffset(), EstimationSettings.DEFAULT);
            r.add(e);
            boolean right = e.allFound();
            for (int a = 0; a < 3; a++) right &= kErrorBins(s, e, a) < 0.5;
            if (right) r.right++;
        }
        return r;
    }

    /**
     * Stacks whose last angle has no pattern (modulation 1e-6) and the others m = 0.8: how often that
     * angle is taken as found, on the strength of the others (the per-angle score's false positives).
     */
    static Rates oneAngleWithout(String preset, int size, double photons, int samples, long seed0) {
        Rates r = new Rates(String.format(Locale.ROOT, "angle 3 without pattern, %s, %d px, %.0f photons", preset, size, photons));
        for (int i = 0; i < samples; i++) {
            SimulatedStack s = Simulator.simulate(SimulationSettings.preset(preset).size(size).peakPhotons(photons).modulation(0.8, 0.8, 1e-6).seed(seed0 + i).build());
            EstimationResult e = IlluminationEstimator.estimateDetailed(s.frame(0), s.optics(), s.cameraOffset(), EstimationSettings.DEFAULT);
            r.add(e);
            r.unpatternedAngles++;
            if (e.found(2)) r.unpatternedFound++;
        }
        return r;
    }

    /** Distance of the estimated k from the true one (either sign) in raw Fourier bins. */
    static double kErrorBins(SimulatedStack s, EstimationResult e, int a) {
        double tx = s.parameters().angle(a).kx(), ty = s.parameters().angle(a).ky();
        double ex = e.parameters().angle(a).kx(), ey = e.parameters().angle(a).ky();
        double sign = Math.signum(tx * ex + ty * ey);
        return Math.hypot((sign * ex - tx) * s.width(), (sign * ey - ty) * s.height());
    }

    public static void main(String[] args) {
        int samples = args.length > 0 ? Integer.parseInt(args[0]) : 20;
        String[] presets = SimulationSettings.PRESETS;
        int[] sizes = {64, 84, 128, 256, 512};
        double[] photons = {30, 300, 2000};
        System.out.println("Pattern-free stacks (" + samples + " per row); threshold " + PatternDecision.THRESHOLD);
        System.out.println("| data | stacks | joint score median | 95th percentile | max | angle score 95th percentile | angles found | stacks accepted (false positive) |");
        System.out.println("|---|---|---|---|---|---|---|---|");
        Rates all = new Rates("all pattern-free stacks");
        long seed = 1000;
        for (PatternFreeStacks.Kind kind : PatternFreeStacks.Kind.values())
            for (String preset : presets)
                for (int size : sizes)
                    for (double ph : photons) {
                        if (size == 512 && ph != 300) continue; // large fields cost time and are the easiest (most cells)
                        Rates r = patternFree(kind, preset, size, ph, samples, seed);
                        seed += samples;
                        System.out.println(r.row());
                        all.merge(r);
                    }
        System.out.println(all.row());
        System.out.println();
        System.out.println("Patterned stacks (" + samples + " per row)");
        System.out.println("| data | stacks | joint score median | 95th percentile | max | angle score 95th percentile | angles found | stacks accepted | accepted and right (k within 0.5 bin) |");
        System.out.println("|---|---|---|---|---|---|---|---|---|");
        for (String preset : presets)
            for (int size : new int[] {64, 84, 128, 256})
                for (double[] pm : new double[][] {{30, 0.8}, {100, 0.8}, {300, 0.3}, {1000, 0.15}}) {
                    Rates r = patterned(preset, size, pm[0], pm[1], samples, seed);
                    seed += samples;
                    System.out.println(r.row() + String.format(Locale.ROOT, " %.1f %% |", 100.0 * r.right / r.stacks));
                }
        System.out.println();
        System.out.println("Stacks with angle 3 unpatterned (" + samples + " per row)");
        System.out.println("| data | stacks | joint score median | 95th percentile | max | angle score 95th percentile | angles found | stacks accepted | angle 3 found (false positive) |");
        System.out.println("|---|---|---|---|---|---|---|---|---|");
        Rates without = new Rates("all stacks with angle 3 unpatterned");
        for (String preset : presets)
            for (int size : new int[] {64, 128, 256})
                for (double ph : new double[] {300, 2000}) {
                    Rates r = oneAngleWithout(preset, size, ph, samples, seed);
                    seed += samples;
                    System.out.println(r.row() + String.format(Locale.ROOT, " %.1f %% |", 100.0 * r.unpatternedFound / r.unpatternedAngles));
                    without.merge(r);
                }
        System.out.println(without.row() + String.format(Locale.ROOT, " %.1f %% |", 100.0 * without.unpatternedFound / without.unpatternedAngles));
    }
}
