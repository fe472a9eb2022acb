package org.lagsim.estimate;

import org.lagsim.fourier.Fft2D;
import org.lagsim.fourier.Spectra;
import org.lagsim.model.AngleParameters;
import org.lagsim.model.BandSeparation;
import org.lagsim.model.IlluminationParameters;
import org.lagsim.model.SimFrame;
import org.lagsim.optics.Optics;

import java.util.Locale;

/**
 * Measures the out-of-focus light of one SIM frame: the fraction of the detected light that the
 * pattern does not modulate as it modulates in-focus light.
 *
 * <p>Physics. In-focus light of object frequency q appears in the zero-order band at q with the
 * OTF H(q) and in the +1 band at q + k with H(q + k) and the factor m/2. So the +1 band, moved back
 * by k, says how much of the zero order is in-focus light: at q = 0, the in-focus light's total
 * (flux) is |S(0)| / ((m/2) H(k)), where S is the demodulated +1 band, whatever the object looks like.
 * A layer z away from focus is lit by the same fringes, but its +1 band carries H_z(k) instead of
 * H(k), which vanishes a micrometre or so from focus: its light adds to the zero order and is not
 * explained. The fraction is
 * <pre>
 *   F = 1 - |S(0)| H(0) / (c H(k) A(0)),
 * </pre>
 * with A(0) the zero order's sum. The factor c = m/2 is not taken from the estimated modulation
 * (which the haze itself lowers: the modulation fit divides by a zero order that holds the haze)
 * but measured from the same bands at frequencies q of at least {@link #REFERENCE_LOW} x the cutoff,
 * where out-of-focus light has no signal left: the least-squares slope of S(q) H(q) against
 * A(q) H(q + k), with the noise power of A removed from the denominator. So an error in the
 * estimated modulation does not enter, nor does noise (S(0) and A(0) are sums over the whole
 * field; the slope over thousands of bins). A camera offset enters A(0): F is measured over the
 * background subtracted, and a uniform haze cannot be told from the offset (a layer several
 * micrometres from focus is nearly uniform over a field of 20-30 um). Both images are multiplied by
 * the same edge window as the estimator's, so borders do not streak the spectra.
 *
 * <p>Not measurable when the pattern lies so close to or beyond the cutoff that H(k) is below
 * {@link #MIN_TRANSFER} (TIRF-SIM): the +1 band then carries no in-focus light at q = 0.
 */
public final class OutOfFocusLight {
    /** Lower end of the reference frequencies, in units of the cutoff. */
    public static final double REFERENCE_LOW = 0.25;
    /** Smallest detection OTF at the pattern frequency for which the fraction is measured. */
    public static final double MIN_TRANSFER = 0.02;
    /**
     * Fraction from which automatic optical sectioning turns on (the command line's and Fast LAG
     * SIM's --sectioning auto), chosen from the calibration in docs/filters.md.
     */
    public static final double SECTIONING_THRESHOLD = 0.05;
    private static final int MAX_FIELD = 512;

    private final double fraction;
    private final double fluxFraction;
    private final double[] perAngle;
    private final String reason;

    private OutOfFocusLight(double fraction, double fluxFraction, double[] perAngle, String reason) {
        this.fraction = fraction;
        this.fluxFraction = fluxFraction;
        this.perAngle = perAngle;
        this.reason = reason;
    }

    /**
     * The out-of-focus light above its floor, mean over the angles (0..1; NaN when not measurable):
     * what the decision uses. It does not depend on the camera offset.
     */
    public double fraction() { return fraction; }

    /**
     * The unmodulated share of all the light over the background given, mean over the angles: right
     * when the camera offset is known (a wrong offset counts as unmodulated light, or as missing light).
     */
    public double fluxFraction() { return fluxFraction; }

    /** F of one angle, NaN when not measurable for it. */
    public double fraction(int angle) { return perAngle[angle]; }

    public int nAngles() { return perAngle.length; }

    public boolean measurable() { return !Double.isNaN(fraction); }

    /** Why the fraction could not be measured, null when it was. */
    public String reason() { return reason; }

    /** One line: "out-of-focus light 62 %" or "out-of-focus light not measured: ...". */
    public String describe() {
        // Thin samples read a few percent below 0 (noise and the discrete camera pixels): shown as 0 %.
        return measurable() ? String.format(Locale.ROOT, "out-of-focus light %.0f %%", 100 * Math.max(0, fraction))
                : "out-of-focus light not measured: " + reason;
    }

    @Override public String toString() { return describe(); }

    /**
     * @param frame the raw SIM frame
     * @param background camera offset in ADU, subtracted from every plane
     * @param params the illumination (k-vector and phases per angle) estimated on this or another frame of the series
     */
    public static OutOfFocusLight measure(SimFrame frame, Optics optics, double background, IlluminationParameters params) {
        int nA = frame.nAngles();
        if (params.nAngles() != nA) throw new IllegalArgumentException("the parameters have " + params.nAngles() + " angles, the frame " + nA);
        double[] f = new double[nA];
        String why = null;
        double sum = 0, fluxSum = 0;
        int n = 0;
        for (int a = 0; a < nA; a++) {
            AngleParameters ap = params.angle(a);
            double hk = optics.otf(ap.kx(), ap.ky());
            if (hk < MIN_TRANSFER) {
                f[a] = Double.NaN;
                why = String.format(Locale.ROOT, "the pattern (%.2f x the cutoff) lies where the OTF is below %.2f, so the bands share no low frequencies (TIRF-SIM)",
                        ap.kMagnitude() / optics.cutoffCyclesPerPx(), MIN_TRANSFER);
                continue;
            }
            double[] r = angleFraction(frame, optics, background, ap, a, hk);
            if (r == null || Double.isNaN(r[0])) {
                f[a] = Double.NaN;
                why = "the bands hold no in-focus signal above the noise";
                continue;
            }
            f[a] = r[0];
            sum += f[a];
            fluxSum += r[1];
            n++;
        }
        return n == 0 ? new OutOfFocusLight(Double.NaN, Double.NaN, f, why) : new OutOfFocusLight(sum / n, fluxSum / n, f, null);
    }

    /** Gaussian low-pass of the zero order before its floor is taken, in units of the cutoff: exp(-(q / q0)^2), cut at 2 q0. */
    static final double HAZE_LOWPASS = 0.15;
    /** Percentile of the low-passed zero order taken as its floor (a uniform haze cannot be told from the camera offset). */
    static final double FLOOR_PERCENTILE = 0.01;

    /** {above-floor fraction, flux fraction} of one angle; NaN when the bands hold no signal. */
    private static double[] angleFraction(SimFrame frame, Optics optics, double background, AngleParameters ap, int a, double hk) {
        int cw = Math.min(frame.width(), MAX_FIELD), ch = Math.min(frame.height(), MAX_FIELD);
        int x0 = (frame.width() - cw) / 2, y0 = (frame.height() - ch) / 2;
        int nx = Fft2D.smoothSize(cw), ny = Fft2D.smoothSize(ch);
        float[] win = Spectra.edgeWindow(cw, ch);
        BandSeparation sep = BandSeparation.forPhases(ap.phases());
        int nP = frame.nPhases();
        float[] zero = new float[2 * nx * ny];
        float[] plus = new float[2 * nx * ny];
        double kx = ap.kx(), ky = ap.ky();
        for (int y = 0; y < ch; y++) {
            for (int x = 0; x < cw; x++) {
                int src = (y + y0) * frame.width() + x + x0;
                double z = 0, pr = 0, pi = 0;
                for (int p = 0; p < nP; p++) {
                    double v = frame.plane(a, p)[src] - background;
                    z += sep.zero(p) * v;
                    pr += sep.plusRe(p) * v;
                    pi += sep.plusIm(p) * v;
                }
                double w = win[y * cw + x];
                double t = -2 * Math.PI * (kx * x + ky * y), c = Math.cos(t), s = Math.sin(t);
                int q = 2 * (y * nx + x);
                zero[q] = (float) (w * z);
                plus[q] = (float) (w * (pr * c - pi * s));
                plus[q + 1] = (float) (w * (pr * s + pi * c));
            }
        }
        Fft2D fft = Fft2D.of(nx, ny);
        fft.forward(zero);
        fft.forward(plus);
        double fc = optics.cutoffCyclesPerPx();
        // Noise power per bin of the zero order, from beyond 1.1 x the cutoff where only noise lives.
        double noise = 0;
        long nNoise = 0;
        double nr = 0, ni = 0, den = 0, noiseDen = 0;
        for (int v = 0; v < ny; v++) {
            double fy = Spectra.frequency(v, ny);
            for (int u = 0; u < nx; u++) {
                double fx = Spectra.frequency(u, nx);
                double r = Math.hypot(fx, fy) / fc;
                int i = 2 * (v * nx + u);
                if (r > 1.1) {
                    noise += (double) zero[i] * zero[i] + (double) zero[i + 1] * zero[i + 1];
                    nNoise++;
                    continue;
                }
                if (r < REFERENCE_LOW) continue;
                double h0 = optics.otf(fx, fy), hs = optics.otf(fx + kx, fy + ky);
                if (h0 < 0.05 || hs < 0.05) continue;
                double xr = zero[i] * hs, xi = zero[i + 1] * hs;   // zero order seen through the +1 band's OTF
                double yr = plus[i] * h0, yi = plus[i + 1] * h0;   // +1 band seen through the zero order's OTF
                nr += xr * yr + xi * yi;
                ni += xr * yi - xi * yr;
                den += xr * xr + xi * xi;
                noiseDen += hs * hs;
            }
        }
        if (nNoise >= 64) den -= noiseDen * noise / nNoise;
        if (!(den > 0)) return null;
        double cr = nr / den, ci = ni / den;   // complex m/2 e^{i phase}: +1 band = c x zero order, for in-focus light
        double cm = Math.hypot(cr, ci);
        double a0 = zero[0], s0 = Math.hypot(plus[0], plus[1]);
        if (!(cm > 0) || !(a0 > 0)) return null;
        double flux = 1 - s0 / (cm * hk * a0);
        // The floor: a low percentile of the low-passed zero order over the window's flat interior.
        // The camera offset and a uniform haze sit in it alike, so what lies above it does not depend on the offset.
        double q0 = HAZE_LOWPASS * fc;
        float[] tz = new float[2 * nx * ny];
        for (int v = 0; v < ny; v++) {
            double fy = Spectra.frequency(v, ny);
            for (int u = 0; u < nx; u++) {
                double fx = Spectra.frequency(u, nx), f2 = (fx * fx + fy * fy) / (q0 * q0);
                if (f2 > 4) continue;
                double g = Math.exp(-f2);
                int i = 2 * (v * nx + u);
                tz[i] = (float) (g * zero[i]);
                tz[i + 1] = (float) (g * zero[i + 1]);
            }
        }
        fft.inverse(tz);
        float[] low = new float[cw * ch];
        for (int y = 0; y < ch; y++) for (int x = 0; x < cw; x++) low[y * cw + x] = tz[2 * (y * nx + x)];
        double floor = floor(low, win), winSum = 0;
        for (float w : win) winSum += w;
        double above = a0 - floor * winSum;
        if (!(above > 0)) return null;
        return new double[] {1 - s0 / (cm * hk * above), flux};
    }

    /** The {@link #FLOOR_PERCENTILE} percentile of a windowed image over the window's flat interior. */
    static double floor(float[] img, float[] win) {
        int n = 0;
        for (float w : win) if (w >= 0.999f) n++;
        float[] u = new float[n];
        int j = 0;
        for (int i = 0; i < win.length; i++) if (win[i] >= 0.999f) u[j++] = img[i];
        java.util.Arrays.sort(u);
        return n == 0 ? 0 : u[(int) (FLOOR_PERCENTILE * (n - 1))];
    }

    /**
     * The simulated counterpart of {@link #fraction()} for known images (noise-free, the simulator's
     * truth): the out-of-focus light of one raw plane and all of its light, cropped and windowed as the
     * measurement does; (out-of-focus light - floor x area) / (all light - floor x area) with the floor
     * taken from the low-passed image of all the light.
     */
    public static double aboveFloorOf(float[] outOfFocus, float[] all, int width, int height, Optics optics) {
        int cw = Math.min(width, MAX_FIELD), ch = Math.min(height, MAX_FIELD);
        int x0 = (width - cw) / 2, y0 = (height - ch) / 2;
        int nx = Fft2D.smoothSize(cw), ny = Fft2D.smoothSize(ch);
        float[] win = Spectra.edgeWindow(cw, ch);
        double q0 = HAZE_LOWPASS * optics.cutoffCyclesPerPx();
        Fft2D fft = Fft2D.of(nx, ny);
        float[] c = new float[2 * nx * ny];
        double sumOof = 0, sumAll = 0, winSum = 0;
        for (int y = 0; y < ch; y++)
            for (int x = 0; x < cw; x++) {
                int src = (y + y0) * width + x + x0;
                float w = win[y * cw + x];
                c[2 * (y * nx + x)] = all[src] * w;
                sumOof += outOfFocus[src] * w;
                sumAll += all[src] * w;
                winSum += w;
            }
        fft.forward(c);
        for (int v = 0; v < ny; v++) {
            double fy = Spectra.frequency(v, ny);
            for (int u = 0; u < nx; u++) {
                double fx = Spectra.frequency(u, nx), f2 = (fx * fx + fy * fy) / (q0 * q0);
                float g = f2 > 4 ? 0 : (float) Math.exp(-f2);
                c[2 * (v * nx + u)] *= g;
                c[2 * (v * nx + u) + 1] *= g;
            }
        }
        fft.inverse(c);
        float[] low = new float[cw * ch];
        for (int y = 0; y < ch; y++) for (int x = 0; x < cw; x++) low[y * cw + x] = c[2 * (y * nx + x)];
        double floor = floor(low, win);
        return (sumOof - floor * winSum) / (sumAll - floor * winSum);
    }
}
