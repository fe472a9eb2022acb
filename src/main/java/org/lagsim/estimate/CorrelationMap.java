package org.lagsim.estimate;

import org.lagsim.fourier.Fft2D;
import org.lagsim.model.AngleParameters;
import org.lagsim.model.BandSeparation;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * The coarse search of one angle: the +1 band (separated with nominal phase steps) cross-correlated
 * with the zero order over the whole raw spectrum at once, one FFT of a real-space product on the
 * 2x grid, so nothing wraps around and patterns beyond the widefield cutoff are found through the
 * overlap of the two bands. Both bands are whitened (otherwise the object's low frequencies pull the
 * peak towards small |k|), and every bin is judged against the mean of its own ring of equal |k|:
 * leakage of the zero order and the object's own spectrum raise the map smoothly towards small |k|,
 * which a plain maximum would follow, while a pattern peak stands out from its ring.
 */
final class CorrelationMap {
    /** Bins below this contrast are not offered as peaks: their detection score is below zero in any field. */
    private static final float MIN_CANDIDATE_CONTRAST = 2;
    /** Peaks closer than this (raw Fourier bins) to the camera's Nyquist frequency are camera artefacts. */
    private static final double NYQUIST_GUARD_BINS = 1.5;

    private final EstimationSpectra sp;
    final int angle;
    final double lo, hi;         // searched |k| range, cycles per raw pixel
    private final float[] map;   // complex correlation on the 2x grid
    private final float[] score; // magnitude over ring mean, 0 outside the search region
    private final int regionBins;

    CorrelationMap(EstimationSpectra sp, int angle, EstimationSettings settings) {
        this.sp = sp;
        this.angle = angle;
        double fc = sp.optics.cutoffCyclesPerPx();
        double l = settings.minKFraction() * fc, h = settings.maxKFraction() * fc;
        if (!Double.isNaN(settings.expectedK())) {
            l = Math.max(l, settings.expectedK() * (1 - settings.expectedTolerance()));
            h = Math.min(h, settings.expectedK() * (1 + settings.expectedTolerance()));
        }
        lo = l;
        hi = Math.min(h, 2 * fc);
        BandSeparation nominal = BandSeparation.forPhases(AngleParameters.equidistantPhases(0, sp.nP));
        float[] b2 = sp.toDoubleGrid(sp.whitened(sp.plusBand(angle, nominal), sp.plusNoise(nominal)));
        map = KRefinement.product(sp.a2w, b2);
        Fft2D.of(sp.n2, sp.m2).forward(map);
        score = new float[sp.n2 * sp.m2];
        regionBins = ringNormalise();
        if (regionBins == 0)
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "no spatial frequency between %.3f and %.3f cycles/px to search for the pattern of angle %d: check NA, emission wavelength and pixel size (%s)",
                    lo, hi, angle + 1, sp.optics));
    }

    private boolean inRange(double fx, double fy) {
        if (Math.abs(fx) > 0.5 || Math.abs(fy) > 0.5) return false;
        double f = Math.sqrt(fx * fx + fy * fy);
        return f >= lo && f <= hi;
    }

    private int ring(double fx, double fy) { return (int) Math.round(Math.sqrt(fx * fx + fy * fy) * Math.max(sp.n, sp.m)); }

    /** Fills score with magnitude over ring mean inside the search region; returns the number of bins there. */
    private int ringNormalise() {
        int rings = (int) Math.ceil(hi * Math.max(sp.n, sp.m)) + 2;
        double[] ringSum = new double[rings];
        int[] ringCount = new int[rings];
        int count = 0;
        for (int v = 0; v < sp.m2; v++) {
            double fy = sp.fy2(v);
            for (int u = 0; u < sp.n2; u++) {
                double fx = sp.fx2(u);
                if (!inRange(fx, fy)) continue;
                int i = v * sp.n2 + u;
                float mag = (float) Math.sqrt(map[2 * i] * map[2 * i] + map[2 * i + 1] * map[2 * i + 1]);
                score[i] = mag;
                int r = ring(fx, fy);
                ringSum[r] += mag;
                ringCount[r]++;
                count++;
            }
        }
        for (int v = 0; v < sp.m2; v++) {
            double fy = sp.fy2(v);
            for (int u = 0; u < sp.n2; u++) {
                int i = v * sp.n2 + u;
                if (score[i] == 0) continue;
                int r = ring(sp.fx2(u), fy);
                double mean = ringSum[r] / ringCount[r];
                score[i] = mean > 0 ? (float) (score[i] / mean) : 0f;
            }
        }
        return count;
    }

    /** Independent resolution cells in a region of this many 2x-grid bins: the map is sampled finer than the field resolves. */
    double cells(int bins) { return Math.max(1, bins * (double) sp.cw * sp.ch / ((double) sp.n * sp.m)); }

    /** Independent resolution cells of the whole search region. */
    double searchCells() { return cells(regionBins); }

    /**
     * Resolution cells of the search region within kMin..kMax (cycles/px) and this fraction of all
     * directions: the annulus' area times the field's size (not clipped at the camera's Nyquist frequency).
     */
    double annulusCells(double kMin, double kMax, double directionFraction) {
        double r0 = Math.max(kMin, lo), r1 = Math.min(kMax, hi);
        if (r1 <= r0 || directionFraction <= 0) return 1;
        return Math.max(1, directionFraction * Math.PI * (r1 * r1 - r0 * r0) * sp.cw * sp.ch);
    }

    /** The peaks of this map, strongest first, at most max of them, none within 2 raw bins of a stronger one. */
    List<PeakCandidate> candidates(int max) {
        List<int[]> maxima = new ArrayList<>();
        for (int v = 0; v < sp.m2; v++)
            for (int u = 0; u < sp.n2; u++) {
                int i = v * sp.n2 + u;
                float s = score[i];
                if (s < MIN_CANDIDATE_CONTRAST || !localMaximum(u, v, s) || nearNyquist(sp.fx2(u), sp.fy2(v))) continue;
                maxima.add(new int[] {u, v});
            }
        maxima.sort((a, b) -> Float.compare(score[b[1] * sp.n2 + b[0]], score[a[1] * sp.n2 + a[0]]));
        List<PeakCandidate> out = new ArrayList<>();
        double minSep = 2.0 / Math.min(sp.cw, sp.ch);
        for (int[] p : maxima) {
            PeakCandidate c = candidateAt(p[0], p[1], regionBins);
            boolean close = false;
            for (PeakCandidate o : out) if (Math.hypot(o.kx - c.kx, o.ky - c.ky) < minSep) close = true;
            if (close) continue;
            out.add(c);
            if (out.size() == max) break;
        }
        return out;
    }

    /**
     * The strongest bin within the region (|k| in kMin..kMax, direction within maxDeg of dirRad,
     * either sign of k), scored against the size of that region; null when the region is empty.
     */
    PeakCandidate bestNear(double kMin, double kMax, double dirRad, double maxDeg) {
        int best = -1, bins = 0;
        for (int v = 0; v < sp.m2; v++) {
            double fy = sp.fy2(v);
            for (int u = 0; u < sp.n2; u++) {
                int i = v * sp.n2 + u;
                if (score[i] == 0) continue;
                double fx = sp.fx2(u), f = Math.hypot(fx, fy);
                if (f < kMin || f > kMax || EstimationMath.lineAngleDeg(Math.atan2(fy, fx), dirRad) > maxDeg) continue;
                bins++;
                if (nearNyquist(fx, fy)) continue;
                if (best < 0 || score[i] > score[best]) best = i;
            }
        }
        return best < 0 ? null : candidateAt(best % sp.n2, best / sp.n2, bins);
    }

    /**
     * Largest contrast of the map within one bin of k or of -k, 0 outside the search region: whether
     * a peak found in another angle's map stands out here too.
     */
    double neighbourhoodContrast(double kx, double ky) {
        float best = 0;
        // One raw bin spans n / cw bins of the (zero-padded) map.
        int ru = Math.max(1, Math.round((float) sp.n / sp.cw)), rv = Math.max(1, Math.round((float) sp.m / sp.ch));
        for (int sign = -1; sign <= 1; sign += 2) {
            int u0 = (int) Math.round(sign * kx * sp.n), v0 = (int) Math.round(sign * ky * sp.m);
            for (int dv = -rv; dv <= rv; dv++)
                for (int du = -ru; du <= ru; du++)
                    best = Math.max(best, score[Fft2D.binOf(v0 + dv, sp.m2) * sp.n2 + Fft2D.binOf(u0 + du, sp.n2)]);
        }
        return best;
    }

    private boolean nearNyquist(double fx, double fy) {
        return 0.5 - Math.abs(fx) < NYQUIST_GUARD_BINS / sp.cw || 0.5 - Math.abs(fy) < NYQUIST_GUARD_BINS / sp.ch;
    }

    private boolean localMaximum(int u, int v, float s) {
        for (int dv = -1; dv <= 1; dv++)
            for (int du = -1; du <= 1; du++) {
                if (du == 0 && dv == 0) continue;
                int j = Fft2D.binOf(v + dv, sp.m2) * sp.n2 + Fft2D.binOf(u + du, sp.n2);
                if (score[j] > s) return false;
            }
        return true;
    }

    private PeakCandidate candidateAt(int u, int v, int bins) {
        double c = magAt(u, v);
        double su = Fft2D.signedIndex(u, sp.n2) + EstimationMath.parabola(magAt(u - 1, v), c, magAt(u + 1, v));
        double sv = Fft2D.signedIndex(v, sp.m2) + EstimationMath.parabola(magAt(u, v - 1), c, magAt(u, v + 1));
        double contrast = score[v * sp.n2 + u];
        return new PeakCandidate(su / sp.n, sv / sp.m, contrast, PatternDecision.significance(contrast, cells(bins)));
    }

    private double magAt(int u, int v) {
        int i = 2 * (Fft2D.binOf(v, sp.m2) * sp.n2 + Fft2D.binOf(u, sp.n2));
        return Math.hypot(map[i], map[i + 1]);
    }
}
