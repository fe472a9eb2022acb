package org.lagsim.layout;

/**
 * Decides whether a SIM frame was stored phases fastest or angles fastest. The three phases of one
 * angle sum to the widefield image (the pattern cancels), so under the right grouping the group
 * sums are the same image three times; under the wrong grouping each sum still carries pattern
 * stripes and the sums differ. This needs no Fourier transform and no knowledge of the optics.
 */
public final class RawOrderDetector {
    /** Below this ratio of mismatch between the two groupings the data do not tell them apart. */
    public static final double MIN_CONFIDENCE = 1.5;

    private RawOrderDetector() {}

    /** The outcome: the order, and how many times worse the other grouping matched (1 = undecided). */
    public static final class Result {
        private final RawOrder order;
        private final double confidence;

        Result(RawOrder order, double confidence) {
            this.order = order;
            this.confidence = confidence;
        }

        public RawOrder order() { return order; }
        public double confidence() { return confidence; }
        public boolean isConfident() { return confidence >= MIN_CONFIDENCE; }

        @Override
        public String toString() {
            return String.format(java.util.Locale.ROOT, "%s (the other order fits %.1fx worse)", order.label(), confidence);
        }
    }

    /**
     * @param planes the frame's planes in file order (nAngles x nPhases of them)
     * @return PHASES_FASTEST or ANGLES_FASTEST with its confidence; phases fastest when undecided
     */
    public static Result detect(float[][] planes, int nAngles, int nPhases) {
        if (planes.length != nAngles * nPhases)
            throw new IllegalArgumentException("got " + planes.length + " planes; detecting the raw order needs "
                    + nAngles * nPhases + " (" + nAngles + " angles x " + nPhases + " phases)");
        double phasesFastest = mismatch(planes, nAngles, nPhases, RawOrder.PHASES_FASTEST);
        double anglesFastest = mismatch(planes, nAngles, nPhases, RawOrder.ANGLES_FASTEST);
        if (anglesFastest < phasesFastest)
            return new Result(RawOrder.ANGLES_FASTEST, phasesFastest / Math.max(anglesFastest, 1e-30));
        return new Result(RawOrder.PHASES_FASTEST, anglesFastest / Math.max(phasesFastest, 1e-30));
    }

    /** Relative spread of the per-angle sums under an assumed order, each sum normalised to mean 1. */
    static double mismatch(float[][] planes, int nAngles, int nPhases, RawOrder order) {
        int n = planes[0].length;
        double[][] sums = new double[nAngles][n];
        for (int a = 0; a < nAngles; a++) {
            double total = 0;
            for (int p = 0; p < nPhases; p++) {
                float[] pl = planes[order.planeIndex(a, p, nAngles, nPhases)];
                for (int i = 0; i < n; i++) sums[a][i] += pl[i];
            }
            for (int i = 0; i < n; i++) total += sums[a][i];
            double scale = total == 0 ? 1 : n / total;
            // Angles may differ in brightness (SLM efficiency), so compare shapes, not levels.
            for (int i = 0; i < n; i++) sums[a][i] *= scale;
        }
        double acc = 0;
        for (int i = 0; i < n; i++) {
            double mean = 0;
            for (int a = 0; a < nAngles; a++) mean += sums[a][i];
            mean /= nAngles;
            for (int a = 0; a < nAngles; a++) {
                double d = sums[a][i] - mean;
                acc += d * d;
            }
        }
        return acc / n;
    }
}
