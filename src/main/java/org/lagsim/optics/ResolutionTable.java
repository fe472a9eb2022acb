package org.lagsim.optics;

/**
 * Expected resolution gains of the LAG SIM for each lens, laser line and SLM mode (thesis Table 2.1).
 * Used to warn when the measured pattern does not match the configuration.
 */
public final class ResolutionTable {
    private ResolutionTable() {}

    private static final Object[][] ROWS = {
        {Lens.WATER_60X, 488, 525, SlmMode.SIM, 1.59},
        {Lens.WATER_60X, 561, 600, SlmMode.SIM, 1.67},
        {Lens.WATER_60X, 640, 676, SlmMode.SIM, 1.61},
        {Lens.WATER_60X, 488, 525, SlmMode.TIRF_SIM, 1.78},
        {Lens.WATER_60X, 640, 676, SlmMode.TIRF_SIM, 1.76},
        {Lens.TIRF_100X, 488, 525, SlmMode.SIM, 1.78},
        {Lens.TIRF_100X, 561, 600, SlmMode.SIM, 1.89},
        {Lens.TIRF_100X, 640, 676, SlmMode.SIM, 1.80},
        {Lens.TIRF_100X, 488, 525, SlmMode.TIRF_SIM, 2.04},
        {Lens.TIRF_100X, 640, 676, SlmMode.TIRF_SIM, 2.01},
    };

    /** Laser line (nm) to the emission wavelength LAG SIM uses for it; NaN when unknown. */
    public static double emissionForLaser(int laserNm) {
        for (Object[] r : ROWS) if ((Integer) r[1] == laserNm) return (Integer) r[2];
        return Double.NaN;
    }

    /**
     * Expected gain for a lens, emission wavelength (matched to the nearest table row within 15 nm)
     * and SLM mode; NaN when the table has no such combination (for example a custom lens).
     */
    public static double expectedGain(Lens lens, double emissionNm, SlmMode mode) {
        double best = Double.NaN, bestD = 15.0001;
        for (Object[] r : ROWS) {
            if (r[0] != lens || r[3] != mode) continue;
            double d = Math.abs((Integer) r[2] - emissionNm);
            if (d < bestD) { bestD = d; best = (Double) r[4]; }
        }
        return best;
    }

    /** Pattern frequency in cycles per raw pixel that gives the expected gain, NaN when unknown. */
    public static double expectedPatternCyclesPerPx(Lens lens, double emissionNm, SlmMode mode) {
        double g = expectedGain(lens, emissionNm, mode);
        if (Double.isNaN(g) || lens == Lens.CUSTOM) return Double.NaN;
        return (g - 1) * lens.optics(emissionNm).cutoffCyclesPerPx();
    }
}
