package org.lagsim.estimate;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * Chooses the pattern vectors of all angles together. Each angle offers its strongest correlation
 * peaks; peaks that also stand out at the same place in another angle's map are dropped (a real
 * pattern turns with the angle; a camera's fixed pattern or the object's own periodicity does not).
 * Of the rest, the set that fits a 2-beam instrument best is taken: one |k| within KMAG_SPREAD,
 * directions 180/nAngles degrees apart within DIRECTION_TOLERANCE, largest summed detection score.
 * An angle may stay empty when none of its peaks fits; an angle left empty or whose peak is too
 * weak is then searched in the small region the found angles predict, which judges its peak
 * against that region's size rather than the whole spectrum's.
 */
final class JointSelection {
    /** Peaks offered per angle. */
    static final int CANDIDATES = 6;
    /** Largest relative spread of |k| between angles (real instruments show up to about 5 %). */
    static final double KMAG_SPREAD = 0.08;
    /** Largest deviation (degrees) of the angle between two pattern directions from a multiple of 180 / nAngles. */
    static final double DIRECTION_TOLERANCE = 12;
    /** A peak whose contrast at the same k in another angle's map is at least this fraction of its own is an artefact. */
    private static final double SHARED_FRACTION = 0.5;
    /** ... and at least this contrast there (a random bin of a ring rarely reaches it). */
    private static final double SHARED_MIN_CONTRAST = 3.5;

    private JointSelection() {}

    /** The chosen peaks with their detection scores. */
    static final class Choice {
        /** One peak per angle, never null. */
        final PeakCandidate[] peaks;
        /**
         * Score of all angles' peaks together over the whole spectrum: the smaller of their joint
         * score (PatternDecision.jointSignificance) and the strongest peak's own score there.
         */
        final double jointScore;
        /** Per angle: the score of its peak within the region the other angles' peaks leave for it. */
        final double[] angleScores;

        Choice(PeakCandidate[] peaks, double jointScore, double[] angleScores) {
            this.peaks = peaks;
            this.jointScore = jointScore;
            this.angleScores = angleScores;
        }
    }

    /** One chosen peak per angle and its scores, and the notes on choices a reader should know about. */
    static Choice choose(CorrelationMap[] maps, List<String> notes) {
        int nA = maps.length;
        List<List<PeakCandidate>> offered = new ArrayList<>();
        for (int a = 0; a < nA; a++) offered.add(withoutSharedPeaks(maps, a, notes));
        int perAngle = nA <= 4 ? CANDIDATES : Math.max(2, (int) Math.floor(Math.pow(20000, 1.0 / nA)));
        for (List<PeakCandidate> l : offered) while (l.size() > perAngle) l.remove(l.size() - 1);
        PeakCandidate[] best = new PeakCandidate[nA];
        search(offered, 0, new PeakCandidate[nA], best, new double[] {Double.NEGATIVE_INFINITY});
        for (int a = 0; a < nA; a++) {
            if (best[a] != null) continue;
            PeakCandidate near = predicted(maps[a], best, a);
            if (near != null) {
                notes.add(String.format(Locale.ROOT, "angle %d: searched where the other angles predict the pattern and found %s", a + 1, near));
                best[a] = near;
            }
        }
        for (int a = 0; a < nA; a++) {
            PeakCandidate strongest = offered.get(a).isEmpty() ? null : offered.get(a).get(0);
            if (best[a] == null) best[a] = strongest != null ? strongest : maps[a].bestNear(maps[a].lo, maps[a].hi, 0, 90);
            if (best[a] == null) throw new IllegalArgumentException("angle " + (a + 1) + ": the correlation map has no peak away from the camera's Nyquist frequency: check the pixel size");
            if (strongest != null && strongest != best[a] && strongest.significance >= PatternDecision.THRESHOLD)
                notes.add(String.format(Locale.ROOT, "angle %d: the strongest peak (%s) does not fit the other angles; kept %s", a + 1, strongest, best[a]));
        }
        return scored(maps, best);
    }

    /**
     * The scores of one peak per angle. The joint score counts the sets of resolution cells that fit
     * one instrument: every cell of the strongest angle's search region, times, for each further
     * angle (by decreasing contrast), the cells that fit the angles before it. Each angle's own score
     * counts the cells of its map that fit all the other angles' peaks.
     */
    static Choice scored(CorrelationMap[] maps, PeakCandidate[] peaks) {
        int nA = peaks.length;
        Integer[] order = new Integer[nA];
        for (int a = 0; a < nA; a++) order[a] = a;
        java.util.Arrays.sort(order, (x, y) -> Double.compare(peaks[y].contrast, peaks[x].contrast));
        double log10Sets = Math.log10(maps[order[0]].searchCells());
        boolean[] given = new boolean[nA];
        given[order[0]] = true;
        for (int i = 1; i < nA; i++) {
            log10Sets += Math.log10(Math.max(1, fittingCells(maps[order[i]], peaks, order[i], given)));
            given[order[i]] = true;
        }
        double[] contrasts = new double[nA], angleScores = new double[nA];
        for (int a = 0; a < nA; a++) {
            contrasts[a] = peaks[a].contrast;
            boolean[] others = new boolean[nA];
            java.util.Arrays.fill(others, true);
            others[a] = false;
            angleScores[a] = nA == 1 ? peaks[a].significance : PatternDecision.significance(peaks[a].contrast, fittingCells(maps[a], peaks, a, others));
        }
        // On small pattern-free fields the joint score alone reads high (median 1-2 on noise at
        // 64-84 px where a p-value's would be 0.3: the map's tails are heavier than Rayleigh's), so
        // the strongest angle must also stand out over the whole spectrum on its own.
        double strongestAlone = PatternDecision.significance(peaks[order[0]].contrast, maps[order[0]].searchCells());
        return new Choice(peaks, Math.min(strongestAlone, PatternDecision.jointSignificance(contrasts, log10Sets)), angleScores);
    }

    /**
     * Resolution cells of angle a's search region where a peak would fit the given angles' peaks:
     * |k| within KMAG_SPREAD of all of them and a direction that fits each (directionsFit). The
     * region is an annulus cut into sectors; its area is computed, not clipped at the camera's
     * Nyquist frequency (which only overcounts, keeping the score conservative).
     */
    static double fittingCells(CorrelationMap map, PeakCandidate[] peaks, int a, boolean[] given) {
        int nA = peaks.length;
        double kMin = 0, kMax = Double.POSITIVE_INFINITY;
        boolean any = false;
        for (int b = 0; b < nA; b++) {
            if (b == a || !given[b]) continue;
            any = true;
            kMin = Math.max(kMin, peaks[b].kMag() / (1 + KMAG_SPREAD));
            kMax = Math.min(kMax, peaks[b].kMag() * (1 + KMAG_SPREAD));
        }
        if (!any) return map.searchCells();
        int steps = 720, allowed = 0;
        for (int i = 0; i < steps; i++) {
            double dir = Math.PI * (i + 0.5) / steps;
            boolean ok = true;
            for (int b = 0; b < nA && ok; b++) if (b != a && given[b] && !directionsFit(dir, peaks[b].angle(), nA)) ok = false;
            if (ok) allowed++;
        }
        return map.annulusCells(kMin, kMax, allowed / (double) steps);
    }

    /** The angle's peaks, strongest first, minus those that stand out at the same k in another angle too. */
    private static List<PeakCandidate> withoutSharedPeaks(CorrelationMap[] maps, int a, List<String> notes) {
        List<PeakCandidate> out = new ArrayList<>();
        for (PeakCandidate c : maps[a].candidates(2 * CANDIDATES)) {
            int other = -1;
            for (int b = 0; b < maps.length && other < 0; b++) {
                if (b == a) continue;
                double there = maps[b].neighbourhoodContrast(c.kx, c.ky);
                if (there >= SHARED_MIN_CONTRAST && there >= SHARED_FRACTION * c.contrast) other = b;
            }
            if (other < 0) {
                out.add(c);
            } else if (c.significance >= PatternDecision.THRESHOLD) {
                notes.add(String.format(Locale.ROOT, "angle %d: ignored the peak at %s: angle %d has it too, so it comes from the camera or the object, not the pattern",
                        a + 1, c, other + 1));
            }
        }
        return out;
    }

    /** Depth-first over one peak (or none) per angle, keeping the consistent set with the largest summed squared contrast. */
    private static void search(List<List<PeakCandidate>> offered, int a, PeakCandidate[] current, PeakCandidate[] best, double[] bestScore) {
        if (a == current.length) {
            // Summed squared contrast: the log-likelihood of the peaks, so a complete set of moderate
            // peaks beats one strong peak with the others left empty.
            double s = 0;
            for (PeakCandidate c : current) if (c != null) s += c.contrast * c.contrast;
            if (s > bestScore[0]) {
                bestScore[0] = s;
                System.arraycopy(current, 0, best, 0, current.length);
            }
            return;
        }
        for (PeakCandidate c : offered.get(a)) {
            if (!fits(c, current, a)) continue;
            current[a] = c;
            search(offered, a + 1, current, best, bestScore);
        }
        current[a] = null;
        search(offered, a + 1, current, best, bestScore);
    }

    /** Whether c agrees in |k| and direction with the peaks already chosen for angles 0..a-1. */
    private static boolean fits(PeakCandidate c, PeakCandidate[] chosen, int a) {
        double kMin = c.kMag(), kMax = c.kMag();
        for (int b = 0; b < a; b++) {
            if (chosen[b] == null) continue;
            kMin = Math.min(kMin, chosen[b].kMag());
            kMax = Math.max(kMax, chosen[b].kMag());
            if (!directionsFit(c.angle(), chosen[b].angle(), chosen.length)) return false;
        }
        return kMax <= kMin * (1 + KMAG_SPREAD);
    }

    /** Two pattern lines of an nA-angle instrument are a non-zero multiple of 180 / nA degrees apart. */
    static boolean directionsFit(double a, double b, int nA) {
        if (nA < 2) return true;
        double d = EstimationMath.lineAngleDeg(a, b), step = 180.0 / nA;
        double multiple = Math.round(d / step);
        return multiple >= 1 && Math.abs(d - multiple * step) <= DIRECTION_TOLERANCE;
    }

    /**
     * The strongest peak of angle a in the region the found angles predict: |k| within KMAG_SPREAD of
     * their mean, directions a multiple of 180 / nA from theirs and away from every found direction.
     * Null when no angle is found.
     */
    private static PeakCandidate predicted(CorrelationMap map, PeakCandidate[] chosen, int a) {
        int nA = chosen.length;
        double kSum = 0;
        List<Double> dirs = new ArrayList<>();
        for (int b = 0; b < nA; b++) {
            if (b == a || chosen[b] == null) continue;
            kSum += chosen[b].kMag();
            dirs.add(chosen[b].angle());
        }
        if (dirs.isEmpty()) return null;
        double k = kSum / dirs.size();
        PeakCandidate best = null;
        // Candidate directions: the found ones turned by multiples of 180 / nA, unless another found angle already points there.
        for (double d : dirs)
            for (int j = 1; j < nA; j++) {
                double dir = d + Math.PI * j / nA;
                boolean taken = false;
                for (double o : dirs) if (EstimationMath.lineAngleDeg(dir, o) < DIRECTION_TOLERANCE) taken = true;
                if (taken) continue;
                PeakCandidate c = map.bestNear(k / (1 + KMAG_SPREAD), k * (1 + KMAG_SPREAD), dir, DIRECTION_TOLERANCE);
                if (c != null && (best == null || c.significance > best.significance)) best = c;
            }
        return best;
    }
}
