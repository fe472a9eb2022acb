package org.lagsim.recon;

import org.lagsim.fourier.Fft2D;
import org.lagsim.fourier.Spectra;
import org.lagsim.model.AngleParameters;
import org.lagsim.model.FrameCheck;
import org.lagsim.model.IlluminationParameters;
import org.lagsim.model.SimFrame;
import org.lagsim.optics.Optics;

import java.lang.ref.SoftReference;
import java.util.stream.IntStream;

/**
 * Everything that depends only on the field size, optics, illumination parameters and filter
 * settings, precomputed once: OTF weights, Wiener denominator, apodisation, attenuation. One plan
 * reconstructs any number of frames, from several threads at once.
 *
 * <p>Per frame it costs one FFT per angle plus one for the zero-order bands on the raw grid, and one
 * inverse FFT on the 2x grid: the bands are separated in real space (the separation is the same
 * linear combination at every frequency), the sub-bin part of each pattern shift is applied as a
 * phase ramp on the raw grid before the transform, the whole-bin part is an index offset when the
 * weighted band is added onto the 2x spectrum, and the -1 band is the conjugate mirror of the +1
 * band. {@link FramePath} does that work with the tables built here.
 */
public final class ReconstructionPlan {
    private final int width, height;      // raw field
    private final int wp, hp;             // padded raw transform size
    private final int w2, h2;             // 2x transform size
    private final Optics optics;
    private final IlluminationParameters params;
    private final FilterSettings filters;
    private final FramePath path;
    /** Kept while memory allows, for {@link #withFilters}: the costliest table of a plan. */
    private final SoftReference<float[]> keptDenominator;
    /** Kept likewise: the band OTFs on the raw grid, which depend on the same things as the denominator. */
    private final SoftReference<float[][]> keptBandOtf;
    /** With attenuation, the denominator without the notch (for the in-focus transfer); null without. */
    private final SoftReference<float[]> keptPlainDenominator;

    private ReconstructionPlan(int width, int height, Optics optics, IlluminationParameters params, FilterSettings filters, float[] den, float[] den0,
            float[][] bandOtf) {
        this.width = width;
        this.height = height;
        this.optics = optics;
        this.params = params;
        this.filters = filters;
        this.wp = Spectra.paddedSize(width);
        this.hp = Spectra.paddedSize(height);
        this.w2 = 2 * wp;
        this.h2 = 2 * hp;
        if (!filters.attenuation()) den0 = null;
        if (den == null || filters.attenuation() && den0 == null) {
            float[][] d = denominators();
            den = d[0];
            den0 = d[1];
        }
        keptDenominator = new SoftReference<>(den);
        keptPlainDenominator = new SoftReference<>(den0);
        RichardsonLucy rlOut = null;
        if (filters.scheme().rlOut()) {
            // RL out: the combined bands are the object seen through the effective OTF den(g); normalise it to 1 at 0.
            double d0 = den[0];
            float[] otf = new float[w2 * h2];
            for (int i = 0; i < otf.length; i++) otf[i] = (float) (den[i] / d0);
            rlOut = new RichardsonLucy(w2, h2, otf);
        }
        RichardsonLucy rlIn = null;
        if (filters.scheme().rlIn()) {
            float[] otf = new float[wp * hp];
            for (int v = 0; v < hp; v++)
                for (int u = 0; u < wp; u++)
                    otf[v * wp + u] = (float) optics.otf(Spectra.frequency(u, wp), Spectra.frequency(v, hp));
            rlIn = new RichardsonLucy(wp, hp, otf);
        }
        if (bandOtf == null) bandOtf = new float[params.nAngles() + 1][];
        path = new FramePath(this, outputFilter(den, den0), rlIn, rlOut, bandOtf);
        keptBandOtf = new SoftReference<>(bandOtf);
    }

    /**
     * Wiener: A / (den + w^2), scaled to unit transfer at zero frequency; RL out: 1 / den(0). With
     * OTF attenuation the in-focus light's transfer is kept exactly as it is without: the filter is
     * A u den0 / (den (den0 + w^2)), den0 the denominator without the notch, so the notch changes
     * which band each frequency is taken from but not how much of it the result keeps. (Dividing
     * the notched sum by den + w^2 instead lets w^2 act on the smaller notched denominator: with a
     * pattern near or beyond the cutoff the low frequencies then lost up to 14 % against the rest.)
     */
    private float[] outputFilter(float[] den, float[] den0) {
        float[] outputFilter = new float[w2 * h2];
        if (filters.scheme().rlOut()) {
            java.util.Arrays.fill(outputFilter, (float) (1 / (double) den[0]));
            return outputFilter;
        }
        double fc = optics.cutoffCyclesPerPx();
        double w2p = filters.wienerParameter() * filters.wienerParameter();
        double apoRadius = filters.apoCutoff() * fc;
        double exponent = Math.sqrt(2) * filters.apoStrength();
        // Unit transfer at zero frequency, den/(den + w^2) = 1 there: the output's intensity units
        // (those of one raw image) then do not depend on the Wiener parameter.
        float[] plain = den0 != null ? den0 : den;
        double unit = (plain[0] + w2p) / plain[0];
        // The apodisation depends on |gx| and |gy| only: one quadrant of powers serves all four.
        int qw = w2 / 2 + 1, qh = h2 / 2 + 1;
        double[] apo = new double[qw * qh];
        for (int sv = 0; sv < qh; sv++) {
            double gy = sv / (double) hp;
            for (int su = 0; su < qw; su++) {
                double gx = su / (double) wp;
                double r = Math.sqrt(gx * gx + gy * gy) / apoRadius;
                apo[sv * qw + su] = r >= 1 ? 0 : Math.pow(1 - r, exponent);
            }
        }
        IntStream.range(0, h2).parallel().forEach(v -> {
            int qv = Math.abs(Fft2D.signedIndex(v, h2)) * qw;
            for (int u = 0; u < w2; u++) {
                double a = apo[qv + Math.abs(Fft2D.signedIndex(u, w2))];
                int i = v * w2 + u;
                double f;
                if (a == 0) f = 0;
                else if (den0 == null) f = unit * a / (den[i] + w2p);
                else f = den[i] > 0 ? unit * a * den0[i] / ((double) den[i] * (den0[i] + w2p)) : 0;
                outputFilter[i] = (float) f;
            }
        });
        return outputFilter;
    }

    /**
     * OTF used to weight a band at detection frequency (fx, fy) cycles/px, measured from the band's
     * own origin: {@link #bandWeight}, times the optical-sectioning notch when OTF attenuation is on.
     * Every band is notched, the shifted ones too: the fringes of a 2-beam pattern reach through the
     * whole depth, so a defocused layer's light is in the shifted bands near their own origin, with
     * the contrast of the defocused OTF at the pattern frequency (ShiftedBandNotchTest).
     */
    double weightedOtf(double fx, double fy) { return weight(optics, filters, fx, fy); }

    private static double weight(Optics optics, FilterSettings filters, double fx, double fy) {
        double o = bandWeight(optics, filters, fx, fy);
        return o == 0 || !filters.attenuation() ? o : o * notch(optics, filters, fx, fy);
    }

    /**
     * A band's weight before the notch: its transfer function for the Wiener stage, the plain
     * detection OTF for RL out. RL out needs a combined image whose point-spread function is
     * (nearly) non-negative: weighting with the plain OTF keeps it so (the PSF's negative part is
     * 0.2-1.3 % of the positive part), while weighting RL in's bands with RL's linearised transfer
     * gave a flat-topped OTF with a steep edge whose PSF rings (negative part 21-29 %); the blurred
     * estimate then went to zero beside bright structures, d / (H conv e) hit the floor, and RL in
     * + RL out grew by 100x per step.
     */
    private static double bandWeight(Optics optics, FilterSettings filters, double fx, double fy) {
        return filters.scheme().rlOut() ? optics.otf(fx, fy) : dataOtf(optics, filters, fx, fy);
    }

    /**
     * Transfer function of the bands as they enter the Wiener stage: the detection OTF, or after RL
     * in its linearised effect (the raw images are already partly deconvolved; weighting them with
     * the plain OTF again would deconvolve twice).
     */
    private static double dataOtf(Optics optics, FilterSettings filters, double fx, double fy) {
        double o = optics.otf(fx, fy);
        return filters.scheme().rlIn() ? RichardsonLucy.linearTransfer(o, filters.rlSteps()) : o;
    }

    /** Optical-sectioning notch around a band's own origin: 1 - strength exp(-4 ln2 d^2 / FWHM^2), d in 1/um. */
    private static double notch(Optics optics, FilterSettings filters, double fx, double fy) {
        double dUm = optics.toPerUm(Math.sqrt(fx * fx + fy * fy));
        double fwhm = filters.attFwhm();
        return 1 - filters.attStrength() * Math.exp(-4 * Math.log(2) * dUm * dUm / (fwhm * fwhm));
    }

    /**
     * Sum over all bands of (weighted OTF) x (band OTF) at each 2x-grid frequency: the Wiener
     * denominator without w^2, with the notch when asked (the notch enters once, as a weight).
     */
    float[] denominator() { return denominators()[0]; }

    /** The denominator with the plan's band weights and, with attenuation, the one without the notch (else null), in one pass. */
    private float[][] denominators() {
        boolean att = filters.attenuation();
        float[] den = new float[w2 * h2], den0 = att ? new float[w2 * h2] : null;
        // Every value depends on its own frequency only: rows in parallel give the same table.
        IntStream.range(0, h2).parallel().forEach(v -> {
            double[] sums = new double[2];
            double gy = Fft2D.signedIndex(v, h2) / (double) hp;
            for (int u = 0; u < w2; u++) {
                double gx = Fft2D.signedIndex(u, w2) / (double) wp;
                bandSums(optics, filters, params, gx, gy, sums);
                den[v * w2 + u] = (float) sums[0];
                if (att) den0[v * w2 + u] = (float) sums[1];
            }
        });
        return new float[][] {den, den0};
    }

    /**
     * Into sums: at output frequency (gx, gy), the sum over the bands of weight x transfer with the
     * plan's weights (sums[0], zero order first) and, with attenuation, without the notch (sums[1]).
     */
    private static void bandSums(Optics optics, FilterSettings filters, IlluminationParameters params, double gx, double gy, double[] sums) {
        boolean att = filters.attenuation();
        int nA = params.nAngles();
        double d = dataOtf(optics, filters, gx, gy);
        double s = nA * weight(optics, filters, gx, gy) * d, s0 = att ? nA * bandWeight(optics, filters, gx, gy) * d : 0;
        for (int a = 0; a < nA; a++) {
            AngleParameters ap = params.angle(a);
            double px = gx + ap.kx(), py = gy + ap.ky(), mx = gx - ap.kx(), my = gy - ap.ky();
            double dp = dataOtf(optics, filters, px, py), dm = dataOtf(optics, filters, mx, my);
            s += weight(optics, filters, px, py) * dp + weight(optics, filters, mx, my) * dm;
            if (att) s0 += bandWeight(optics, filters, px, py) * dp + bandWeight(optics, filters, mx, my) * dm;
        }
        sums[0] = s;
        sums[1] = s0;
    }

    /**
     * With OTF attenuation: the shifted bands' share of the weight at zero frequency, 0 to 1 (NaN
     * without attenuation). The notch takes the zero order's low frequencies and the shifted bands
     * must supply them; at zero frequency the out-of-focus light that remains is about 1 minus this
     * share of what it was. A pattern well inside the OTF (60X water lens, 0.67 of the cutoff) gives
     * about 0.95; one at or beyond the cutoff (TIRF) gives 0: the notch can then not tell
     * out-of-focus light from in-focus light.
     */
    public static double attenuationOverlap(Optics optics, IlluminationParameters params, FilterSettings filters) {
        if (!filters.attenuation()) return Double.NaN;
        double d = dataOtf(optics, filters, 0, 0);
        double zero = params.nAngles() * weight(optics, filters, 0, 0) * d;
        double[] sums = new double[2];
        bandSums(optics, filters, params, 0, 0, sums);
        return sums[0] > 0 ? (sums[0] - zero) / sums[0] : 0;
    }

    /** Below this {@link #attenuationOverlap} a run with OTF attenuation gets a warning (docs/filters.md: how it was chosen). */
    public static final double MIN_ATTENUATION_OVERLAP = 0.5;
    /** Pattern frequency / cutoff where the overlap falls to 0.5 with the ideal OTF (0.86 Wiener out, 0.87 RL in), for the message. */
    private static final double OVERLAP_PATTERN_LIMIT = 0.85;

    /**
     * The warning for OTF attenuation with a pattern that leaves the notched low frequencies to
     * bands too weak to supply them, or null (also without attenuation).
     */
    public static String attenuationWarning(Optics optics, IlluminationParameters params, FilterSettings filters) {
        double overlap = attenuationOverlap(optics, params, filters);
        if (!(overlap < MIN_ATTENUATION_OVERLAP)) return null;
        double k = 0;
        for (int a = 0; a < params.nAngles(); a++) k += params.angle(a).kMagnitude() / optics.cutoffCyclesPerPx() / params.nAngles();
        return String.format(java.util.Locale.ROOT,
                "OTF attenuation with the pattern at %.2fx the OTF cutoff: the shifted bands %s, so the notch cannot tell out-of-focus "
                        + "light from in-focus light and removes only about %.0f %% of the out-of-focus light at the lowest frequencies "
                        + "(the in-focus image is kept, at the noise of the weak shifted bands); for TIRF or thin samples reconstruct "
                        + "without attenuation; for thick samples use a pattern well inside the OTF (below about %.2fx the cutoff, "
                        + "e.g. the 60X water lens in optical-sectioning mode at 0.67x)",
                k, overlap <= 0 ? "lie beyond the cutoff and do not overlap the notch" : String.format(java.util.Locale.ROOT,
                        "carry only %.0f %% of the notched low frequencies", 100 * overlap),
                100 * overlap, OVERLAP_PATTERN_LIMIT);
    }

    /**
     * @throws IllegalArgumentException when the parameters don't fit the field (angle count, phases)
     */
    public static ReconstructionPlan create(int width, int height, Optics optics, IlluminationParameters params, FilterSettings filters) {
        if (width < 64 || height < 64)
            throw new IllegalArgumentException("field is " + width + "x" + height + " px; SIM needs at least 64x64 px");
        return new ReconstructionPlan(width, height, optics, params, filters, null, null, null);
    }

    /**
     * A plan for other filter settings on the same field, optics and parameters. The Wiener
     * denominator depends on the band weights only (attenuation, RL in, and after RL in also RL
     * out), not on the Wiener parameter or the apodisation, so a change of those alone reuses it: the Parameter
     * chooser's usual test then costs a fraction of a new plan.
     */
    public ReconstructionPlan withFilters(FilterSettings f) {
        if (f.equals(filters)) return this;
        boolean sameWeights = f.attenuation() == filters.attenuation()
                && (!f.attenuation() || f.attStrength() == filters.attStrength() && f.attFwhm() == filters.attFwhm())
                && f.scheme().rlIn() == filters.scheme().rlIn()
                && (!f.scheme().rlIn() || f.rlSteps() == filters.rlSteps() && f.scheme().rlOut() == filters.scheme().rlOut());
        float[] den = sameWeights ? keptDenominator.get() : null, den0 = sameWeights ? keptPlainDenominator.get() : null;
        float[][] bandOtf = den != null ? keptBandOtf.get() : null;
        return new ReconstructionPlan(width, height, optics, params, f, den, den0, bandOtf);
    }

    /** The output filter on the 2x grid (FFT order), for tests. */
    float[] outputFilter() {
        float[][] d = denominators();
        return outputFilter(d[0], d[1]);
    }

    public int width() { return width; }
    public int height() { return height; }
    public int outputWidth() { return 2 * width; }
    public int outputHeight() { return 2 * height; }
    public Optics optics() { return optics; }
    public IlluminationParameters parameters() { return params; }
    public FilterSettings filters() { return filters; }

    /**
     * Reconstructs one frame; the camera offset is subtracted first. Output is 2 width x 2 height,
     * pixel (i, j) centred at raw coordinate (j/2, i/2), in the intensity units of one raw image.
     * Thread-safe.
     */
    public float[] reconstruct(SimFrame frame, double background) {
        float[] out = new float[outputWidth() * outputHeight()];
        reconstruct(frame, background, out);
        return out;
    }

    /**
     * As {@link #reconstruct(SimFrame, double)}, into a caller's array of 2 width x 2 height
     * pixels: a time series reusing one array per worker allocates nothing per frame.
     */
    public void reconstruct(SimFrame frame, double background, float[] out) {
        checkFrame(frame);
        if (out.length != outputWidth() * outputHeight())
            throw new IllegalArgumentException("output array has " + out.length + " pixels, the result has "
                    + outputWidth() + "x" + outputHeight());
        path.reconstruct(frame, background, out);
        FrameCheck.requireFinite(out, "the reconstructed frame");
    }

    private void checkFrame(SimFrame frame) {
        if (frame.width() != width || frame.height() != height)
            throw new IllegalArgumentException("frame is " + frame.width() + "x" + frame.height() + " but the plan was made for " + width + "x" + height);
        if (frame.nAngles() != params.nAngles())
            throw new IllegalArgumentException("frame has " + frame.nAngles() + " angles but the parameters have " + params.nAngles());
        for (int a = 0; a < params.nAngles(); a++)
            if (params.angle(a).nPhases() != frame.nPhases())
                throw new IllegalArgumentException("frame has " + frame.nPhases() + " phases but angle " + (a + 1) + " has " + params.angle(a).nPhases());
    }

    @Override
    public String toString() {
        return "ReconstructionPlan[" + width + "x" + height + " -> " + outputWidth() + "x" + outputHeight() + ", transform " + wp + "x" + hp
                + ", " + optics + ", " + filters + "]";
    }
}
