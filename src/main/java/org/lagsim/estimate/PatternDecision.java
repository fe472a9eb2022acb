package org.lagsim.estimate;

import java.util.Locale;

/**
 * Whether an angle's pattern was found. The detection score of a correlation peak of contrast c
 * (peak over the mean of its ring) searched among N independent resolution cells is
 * <pre>
 *   score = (pi c^2 / 4) / ln 10 - log10 N
 * </pre>
 * which is -log10 of the chance that noise alone (a Rayleigh-distributed map) puts a peak this
 * high anywhere in the region: it does not grow with the field size or the searched range as the
 * contrast does. THRESHOLD is calibrated (PatternDetectionCalibration, docs/reconstruction.md) on
 * pattern-free stacks (widefield planes, pure noise, periodic objects, fixed-pattern camera noise;
 * several sizes and photon levels) for a false-positive rate below 1 %. A modulation outside
 * MIN_MODULATION..MAX_MODULATION is an estimation failure too: the fit then did not measure a
 * pattern of the kind the reconstruction assumes.
 */
public final class PatternDecision {
    /** Smallest detection score of a found pattern. */
    public static final double THRESHOLD = 2.0;
    public static final double MIN_MODULATION = 0.05;
    public static final double MAX_MODULATION = 1.1;

    private PatternDecision() {}

    static double significance(double contrast, double cells) {
        return Math.PI * contrast * contrast / 4 / Math.log(10) - Math.log10(Math.max(1, cells));
    }

    /**
     * The detection score of a set of peaks, one per angle, that fit one instrument: -log10 of the
     * chance that noise alone puts such a set anywhere, given log10 of the number of consistent sets
     * of resolution cells. Each peak's tail probability is p = exp(-pi c^2 / 4); the product of n
     * independent uniform p-values is below t = prod p with probability t sum_{j<n} (-ln t)^j / j!.
     */
    static double jointSignificance(double[] contrasts, double log10Sets) {
        double lnT = 0;
        for (double c : contrasts) lnT += Math.PI * c * c / 4;
        double term = 1, sum = 1;
        for (int j = 1; j < contrasts.length; j++) {
            term *= lnT / j;
            sum += term;
        }
        return (lnT - Math.log(sum)) / Math.log(10) - Math.max(0, log10Sets);
    }

    /**
     * Refuses an angle whose pattern no other angle confirms: when of several angles only one is
     * found, the scores that found it were measured in the region the other angles' peaks leave for
     * it, but those peaks were then searched where it predicts them and did not stand out, so the
     * "fit" is its own echo. A lone peak that stands out without a matching pattern in any other
     * angle is far more often the object's own periodic structure (a line-pair or grating target at
     * high photon counts, where the object's spectrum, not noise, sets the correlation map's floor)
     * than a pattern that appears in one angle only. Changes failure in place.
     */
    static void unconfirmed(String[] failure) {
        if (failure.length < 2) return;
        int found = -1, count = 0;
        for (int a = 0; a < failure.length; a++) if (failure[a] == null) { found = a; count++; }
        if (count == 1)
            failure[found] = "no other angle confirms its peak (none shows a pattern where a 2-beam instrument would put it), so it may be the object's own periodic structure";
    }

    /**
     * Null when the angle's pattern counts as found, otherwise why not (for the message naming the
     * angle): the angles' peaks together must score at least THRESHOLD over the whole spectrum, and
     * this angle's peak at least THRESHOLD within the region the other angles leave for it.
     */
    static String failure(double jointScore, double score, double modulation) {
        if (jointScore < THRESHOLD)
            return String.format(Locale.ROOT, "the angles' peaks together score %.1f, below the %.1f a pattern needs (noise or the object's own structure can make such peaks)", jointScore, THRESHOLD);
        if (score < THRESHOLD)
            return String.format(Locale.ROOT, "its peak scores %.1f where the other angles put the pattern, below the %.1f a pattern needs", score, THRESHOLD);
        if (!(modulation >= MIN_MODULATION))
            return Double.isNaN(modulation) ? "the modulation fit found no signal"
                    : String.format(Locale.ROOT, "its modulation %.3f is below %.2f", modulation, MIN_MODULATION);
        if (modulation > MAX_MODULATION)
            return String.format(Locale.ROOT, "its modulation %.2f is above %.1f, which no 2-beam pattern gives (the fit locked onto something else)", modulation, MAX_MODULATION);
        return null;
    }
}
