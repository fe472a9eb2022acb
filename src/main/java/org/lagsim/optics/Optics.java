package org.lagsim.optics;

/**
 * The imaging optics of one channel: numerical aperture, emission wavelength and pixel size at the
 * sample, plus an optional OTF damping for real objectives. Units: nm for lengths, spatial
 * frequencies in cycles per raw pixel unless a method name says otherwise.
 */
public final class Optics {
    private final double na;
    private final double emissionNm;
    private final double pixelNm;
    private final double otfDamping;

    /**
     * @param na numerical aperture (0.1..1.7)
     * @param emissionNm emission wavelength in nm (200..2000)
     * @param pixelNm pixel size at the sample in nm (5..2000)
     * @param otfDamping 0 for the ideal OTF; larger values damp high frequencies as real lenses do
     *     (the ideal OTF is multiplied by exp(-otfDamping * r), r = |f| / cutoff)
     */
    public Optics(double na, double emissionNm, double pixelNm, double otfDamping) {
        check(na >= 0.1 && na <= 1.7, "NA " + na + " is outside 0.1..1.7: check the lens (water 1.2, oil TIRF 1.49)");
        check(emissionNm >= 200 && emissionNm <= 2000,
                "emission wavelength " + emissionNm + " nm is outside 200..2000 nm: give it in nm, e.g. 525");
        check(pixelNm >= 5 && pixelNm <= 2000,
                "pixel size " + pixelNm + " nm is outside 5..2000 nm: give the pixel size at the sample in nm, e.g. 65");
        check(otfDamping >= 0 && otfDamping <= 10, "OTF damping " + otfDamping + " is outside 0..10");
        this.na = na;
        this.emissionNm = emissionNm;
        this.pixelNm = pixelNm;
        this.otfDamping = otfDamping;
        this.radialTable = radialTable(otfDamping);
    }

    /** Samples of the radial OTF on [0, 1]: reconstruction plans and the estimator evaluate it millions of times. */
    private static final int TABLE = 16384;
    private final double[] radialTable;
    /**
     * The tables made so far, by damping (the only thing they depend on): the Fiji commands make
     * new Optics for every run and every Parameter chooser test, and a table costs 16385 arc cosines.
     */
    private static final java.util.concurrent.ConcurrentHashMap<Double, double[]> TABLES = new java.util.concurrent.ConcurrentHashMap<>();

    private static double[] radialTable(double damping) {
        double[] t = TABLES.get(damping);
        if (t != null) return t;
        t = new double[TABLE + 2];
        for (int i = 0; i <= TABLE + 1; i++) t[i] = radialOtfExact(Math.min(1, i / (double) TABLE), damping);
        // A handful of dampings in a session; never more than a few tables.
        if (TABLES.size() < 16) TABLES.putIfAbsent(damping, t);
        return t;
    }

    public Optics(double na, double emissionNm, double pixelNm) {
        this(na, emissionNm, pixelNm, 0);
    }

    private static void check(boolean ok, String message) {
        if (!ok) throw new IllegalArgumentException(message);
    }

    public double na() { return na; }
    public double emissionNm() { return emissionNm; }
    public double pixelNm() { return pixelNm; }
    public double otfDamping() { return otfDamping; }

    /** Incoherent cutoff 2 NA / lambda in cycles per raw pixel. */
    public double cutoffCyclesPerPx() { return 2 * na * pixelNm / emissionNm; }

    /** Incoherent cutoff 2 NA / lambda in cycles per micrometre. */
    public double cutoffPerUm() { return 2 * na / emissionNm * 1000; }

    /** Converts a spatial frequency from cycles per raw pixel to cycles per micrometre. */
    public double toPerUm(double cyclesPerPx) { return cyclesPerPx / pixelNm * 1000; }

    /** Converts a spatial frequency from cycles per micrometre to cycles per raw pixel. */
    public double toCyclesPerPx(double perUm) { return perUm * pixelNm / 1000; }

    /** Expected resolution gain 1 + t / O_r of a pattern of frequency t (cycles per raw pixel). */
    public double resolutionGain(double patternCyclesPerPx) { return 1 + patternCyclesPerPx / cutoffCyclesPerPx(); }

    /** Radial part of the OTF: the ideal circular-pupil incoherent OTF at r = |f| / cutoff, times the damping. */
    public double radialOtf(double r) {
        if (r < 0) r = -r;
        if (r >= 1) return 0;
        double t = r * TABLE;
        int i = (int) t;
        double f = t - i;
        return radialTable[i] + f * (radialTable[i + 1] - radialTable[i]);
    }

    private static double radialOtfExact(double r, double damping) {
        if (r >= 1) return 0;
        double v = (2 / Math.PI) * (Math.acos(r) - r * Math.sqrt(1 - r * r));
        return damping == 0 ? v : v * Math.exp(-damping * r);
    }

    /**
     * Full detection OTF at (fx, fy) in cycles per raw pixel: optics times the camera pixel's
     * integration (sinc), since each camera pixel sums the light over its area.
     */
    public double otf(double fx, double fy) {
        double r = Math.sqrt(fx * fx + fy * fy) / cutoffCyclesPerPx();
        if (r >= 1) return 0;
        return radialOtf(r) * sinc(fx) * sinc(fy);
    }

    /** sin(pi f) / (pi f), from a table over |f| < 2 (the detection OTF never needs more). */
    static double sinc(double f) {
        if (f < 0) f = -f;
        if (f >= SINC_RANGE) return sincExact(f);
        double t = f * SINC_STEPS;
        int i = (int) t;
        double w = t - i;
        return SINC_TABLE[i] + w * (SINC_TABLE[i + 1] - SINC_TABLE[i]);
    }

    static double sincExact(double f) {
        if (Math.abs(f) < 1e-9) return 1;
        double a = Math.PI * f;
        return Math.sin(a) / a;
    }

    private static final int SINC_STEPS = 8192;
    private static final double SINC_RANGE = 2;
    private static final double[] SINC_TABLE = new double[(int) (SINC_RANGE * SINC_STEPS) + 2];

    static {
        for (int i = 0; i < SINC_TABLE.length; i++) SINC_TABLE[i] = sincExact(i / (double) SINC_STEPS);
    }

    /** A copy with another emission wavelength (one Optics per channel). */
    public Optics withEmission(double nm) { return new Optics(na, nm, pixelNm, otfDamping); }

    @Override
    public String toString() {
        return String.format(java.util.Locale.ROOT, "Optics[NA=%.3f, emission=%.1f nm, pixel=%.2f nm, damping=%.2f, cutoff=%.4f cycles/px (%.3f /um)]",
                na, emissionNm, pixelNm, otfDamping, cutoffCyclesPerPx(), cutoffPerUm());
    }
}
