package org.lagsim.simulate;

import org.lagsim.fourier.Fft2D;

import java.util.Locale;

/**
 * The incoherent OTF of a circular pupil at a given defocus, computed as the autocorrelation of
 * the pupil function P(rho) = exp(2 pi i z sqrt(n^2 / lambda^2 - rho^2)) for rho < NA / lambda (0
 * beyond): the exact (non-paraxial, scalar) defocus phase of a plane at distance z from focus in
 * a medium of refractive index n. The autocorrelation is taken on a 1024 x 1024 grid (pupil radius
 * 250 samples, zero-padded so the correlation does not wrap) through two FFTs, and the 2D result is
 * averaged over rings into a radial table that is rotationally symmetric like the OTF itself.
 * At z = 0 the table reproduces 2/pi (acos r - r sqrt(1 - r^2)) within 0.0002 (DefocusOtfTest).
 * The OTF is real (the pupil is centrosymmetric) and can be negative at large defocus.
 */
public final class DefocusOtf {
    private static final int GRID = 1024;
    private static final int RADIUS = 250;

    private final double na, immersionIndex, emissionNm, defocusNm;
    /** OTF at a shift of i pupil samples, i = 0..2 RADIUS + 1. */
    private final double[] table;
    private double effectiveRadius;

    /**
     * @param na numerical aperture (at most the immersion index)
     * @param immersionIndex refractive index of the immersion medium (1.333 water, 1.518 oil)
     * @param emissionNm emission wavelength in nm
     * @param defocusNm distance of the imaged plane from focus, in nm (the sign does not matter)
     */
    public DefocusOtf(double na, double immersionIndex, double emissionNm, double defocusNm) {
        if (!(na > 0 && na < immersionIndex))
            throw new IllegalArgumentException(String.format(Locale.ROOT, "NA %.3f must be below the immersion index %.3f", na, immersionIndex));
        if (!(emissionNm > 0) || !Double.isFinite(defocusNm))
            throw new IllegalArgumentException("the emission wavelength must be positive and the defocus finite");
        double steepest = maxPhaseStepWaves(na, immersionIndex, emissionNm, defocusNm);
        if (steepest > 0.5)
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "defocus %.1f um is too far for the pupil computation (the defocus phase changes by %.2f waves per pupil sample at its edge): "
                            + "use at most %.1f um, or the far-defocus layer (the unmodulated Gaussian haze) for deeper layers",
                    defocusNm / 1000, steepest, 0.5 / steepest * Math.abs(defocusNm) / 1000));
        this.na = na;
        this.immersionIndex = immersionIndex;
        this.emissionNm = emissionNm;
        this.defocusNm = defocusNm;
        this.table = compute();
    }

    private double[] compute() {
        int n = GRID;
        float[] p = new float[2 * n * n];
        double rhoC = na / emissionNm, kn = immersionIndex / emissionNm;
        int count = 0;
        for (int v = -RADIUS; v <= RADIUS; v++) {
            for (int u = -RADIUS; u <= RADIUS; u++) {
                double r2 = (u * u + v * v) / (double) (RADIUS * RADIUS);
                if (r2 >= 1) continue;
                double rho = Math.sqrt(r2) * rhoC;
                double phase = 2 * Math.PI * defocusNm * (Math.sqrt(kn * kn - rho * rho) - kn);
                int q = Fft2D.binOf(v, n) * n + Fft2D.binOf(u, n);
                p[2 * q] = (float) Math.cos(phase);
                p[2 * q + 1] = (float) Math.sin(phase);
                count++;
            }
        }
        // Autocorrelation theorem: IFFT(|FFT(P)|^2) is the correlation sum_x P(x + d) conj(P(x)).
        Fft2D fft = Fft2D.of(n, n);
        fft.forward(p);
        for (int i = 0; i < n * n; i++) {
            double re = p[2 * i], im = p[2 * i + 1];
            p[2 * i] = (float) (re * re + im * im);
            p[2 * i + 1] = 0;
        }
        fft.inverse(p);
        int bins = 2 * RADIUS + 2;
        double[] sum = new double[bins];
        double[] weight = new double[bins];
        for (int v = 0; v < n; v++) {
            int sv = Fft2D.signedIndex(v, n);
            for (int u = 0; u < n; u++) {
                int su = Fft2D.signedIndex(u, n);
                double d = Math.sqrt(su * su + sv * sv);
                if (d > 2 * RADIUS + 1) continue;
                // Linear split between the two nearest ring samples.
                int i0 = (int) d;
                double f = d - i0;
                double val = p[2 * (v * n + u)];
                if (i0 < bins) { sum[i0] += (1 - f) * val; weight[i0] += 1 - f; }
                if (i0 + 1 < bins) { sum[i0 + 1] += f * val; weight[i0 + 1] += f; }
            }
        }
        double zero = p[0];
        double[] t = new double[bins];
        for (int i = 0; i < bins; i++) t[i] = weight[i] > 0 ? sum[i] / weight[i] / zero : 0;
        t[0] = 1;
        t[bins - 1] = 0;
        // The discrete pupil is a disk of count samples: its area-equivalent radius maps r = 1 to the correlation's end.
        effectiveRadius = Math.sqrt(count / Math.PI);
        return t;
    }

    /** Largest change of the defocus phase between neighbouring pupil samples (waves), at the pupil's edge. */
    static double maxPhaseStepWaves(double na, double immersionIndex, double emissionNm, double defocusNm) {
        double rhoC = na / emissionNm, kn = immersionIndex / emissionNm, rho = rhoC * (RADIUS - 1) / RADIUS;
        return Math.abs(defocusNm) * rho / Math.sqrt(kn * kn - rho * rho) * rhoC / RADIUS;
    }

    /** The deepest defocus (nm) the pupil computation samples well for these optics. */
    public static double maxDefocusNm(double na, double immersionIndex, double emissionNm) {
        return 0.5 / maxPhaseStepWaves(na, immersionIndex, emissionNm, 1);
    }

    /** OTF at r = |f| / cutoff (cutoff 2 NA / lambda), 1 at r = 0, 0 from r = 1 on. */
    public double at(double r) {
        if (r < 0) r = -r;
        if (r >= 1) return 0;
        double x = r * 2 * effectiveRadius;
        int i = (int) x;
        if (i >= table.length - 1) return 0;
        double f = x - i;
        return table[i] + f * (table[i + 1] - table[i]);
    }

    /**
     * The defocus aberration in waves at the pupil's edge, z (n - sqrt(n^2 - NA^2)) / lambda: a
     * measure of how strongly the plane is out of focus (about 1 wave washes out fine detail).
     */
    public double edgeWaves() {
        return Math.abs(defocusNm) * (immersionIndex - Math.sqrt(immersionIndex * immersionIndex - na * na)) / emissionNm;
    }

    public double na() { return na; }
    public double immersionIndex() { return immersionIndex; }
    public double emissionNm() { return emissionNm; }
    public double defocusNm() { return defocusNm; }
}
