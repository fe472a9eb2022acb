package org.lagsim.estimate;

import java.util.Locale;

/**
 * How to search for the illumination pattern. By default the whole raw spectrum between
 * minKFraction and maxKFraction of the OTF cutoff is searched (limited by the camera's Nyquist
 * frequency); an expected pattern frequency (from a lens/SLM preset) narrows the search to a ring
 * of relative half-width expectedTolerance around it.
 */
public final class EstimationSettings {
    public static final EstimationSettings DEFAULT = new EstimationSettings(0.3, 2.0, Double.NaN, 0.15, 512, true);

    private final double minKFraction;
    private final double maxKFraction;
    private final double expectedK;
    private final double expectedTolerance;
    private final int maxFieldPx;
    private final boolean perImagePhases;

    /**
     * @param minKFraction smallest |k| searched, as a fraction of the OTF cutoff
     * @param maxKFraction largest |k| searched, as a fraction of the OTF cutoff (also capped at Nyquist)
     * @param expectedK expected |k| in cycles per raw pixel, or NaN to search the whole spectrum
     * @param expectedTolerance relative half-width of the ring searched around expectedK
     * @param maxFieldPx fields larger than this are estimated on a central crop of this size (speed)
     * @param perImagePhases fit each raw image's own phase instead of assuming equidistant steps
     */
    public EstimationSettings(double minKFraction, double maxKFraction, double expectedK, double expectedTolerance,
                              int maxFieldPx, boolean perImagePhases) {
        if (!(minKFraction > 0 && minKFraction < maxKFraction))
            throw new IllegalArgumentException("search range " + minKFraction + ".." + maxKFraction + " of the cutoff is empty");
        if (!Double.isNaN(expectedK) && !(expectedK > 0 && expectedK < 1))
            throw new IllegalArgumentException("expected pattern frequency " + expectedK + " cycles/px is outside (0, 1)");
        if (!(expectedTolerance > 0 && expectedTolerance < 1))
            throw new IllegalArgumentException("expected-frequency tolerance " + expectedTolerance + " is outside (0, 1)");
        if (maxFieldPx < 64) throw new IllegalArgumentException("estimation field must be at least 64 px");
        this.minKFraction = minKFraction;
        this.maxKFraction = maxKFraction;
        this.expectedK = expectedK;
        this.expectedTolerance = expectedTolerance;
        this.maxFieldPx = maxFieldPx;
        this.perImagePhases = perImagePhases;
    }

    public double minKFraction() { return minKFraction; }
    public double maxKFraction() { return maxKFraction; }
    public double expectedK() { return expectedK; }
    public double expectedTolerance() { return expectedTolerance; }
    public int maxFieldPx() { return maxFieldPx; }
    public boolean perImagePhases() { return perImagePhases; }

    public EstimationSettings withExpectedK(double k) {
        return new EstimationSettings(minKFraction, maxKFraction, k, expectedTolerance, maxFieldPx, perImagePhases);
    }

    public EstimationSettings withMaxFieldPx(int px) {
        return new EstimationSettings(minKFraction, maxKFraction, expectedK, expectedTolerance, px, perImagePhases);
    }

    @Override
    public String toString() {
        return String.format(Locale.ROOT, "search |k| %.2f..%.2f x cutoff%s, field <= %d px, %s phases", minKFraction, maxKFraction,
                Double.isNaN(expectedK) ? "" : String.format(Locale.ROOT, ", expected %.4f cycles/px +-%.0f%%", expectedK, 100 * expectedTolerance),
                maxFieldPx, perImagePhases ? "per-image" : "equidistant");
    }
}
