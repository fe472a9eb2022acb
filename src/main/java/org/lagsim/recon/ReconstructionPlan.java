package org.lagsim.recon;

import org.lagsim.fourier.Fft2D;
import org.lagsim.fourier.Spectra;
import org.lagsim.model.AngleParameters;
import org.lagsim.model.FrameCheck;
import org.lagsim.model.IlluminationParameters;
import org.lagsim.model.SimFrame;
import org.lagsim.optics.Optics;

import java.lang.ref.SoftReference;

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

    private ReconstructionPlan(int width, int height, Optics optics, IlluminationParameters params, FilterSettings filters, float[] den, float[][] bandOtf) {
        this.width = width;
        this.height = height;
        this.optics = optics;
        this.params = params;
        this.filters = filters;
        this.wp = Spectra.paddedSize(width);
        this.hp = Spectra.paddedSize(height);
        this.w2 = 2 * wp;
        this.h2 = 2 * hp;
        if (den == null) den = denominator();
        keptDenominator = new SoftReference<>(den);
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
        path = new FramePath(this, outputFilter(den), rlIn, rlOut, bandOtf);
        keptBandOtf = new SoftReference<>(bandOtf);
    }

    /** Wiener: A / (den + w^2), scaled to unit transfer at zero frequency; RL out: 1 / den(0). */
    private float[] outputFilter(float[] den) {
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
        double unit = (den[0] + w2p) / den[0];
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
        for (int v = 0; v < h2; v++) {
            int qv = Math.abs(Fft2D.signedIndex(v, h2)) * qw;
            for (int u = 0; u < w2; u++) {
                double a = apo[qv + Math.abs(Fft2D.signedIndex(u, w2))];
                outputFilter[v * w2 + u] = a == 0 ? 0f : (float) (unit * a / (den[v * w2 + u] + w2p));
            }
        }
        return outputFilter;
    }

    /**
     * OTF used to weight a band at detection frequency (fx, fy) cycles/px: the detection OTF, times
     * the optical-sectioning notch around the band's own origin when OTF attenuation is on.
     */
    double weightedOtf(double fx, double fy) {
        double o = bandWeight(fx, fy);
        if (o == 0 || !filters.attenuation()) return o;
        return o * notch(fx, fy);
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
    private double bandWeight(double fx, double fy) {
        return filters.scheme().rlOut() ? optics.otf(fx, fy) : dataOtf(fx, fy);
    }

    /**
     * Transfer function of the bands as they enter the Wiener stage: the detection OTF, or after RL
     * in its linearised effect (the raw images are already partly deconvolved; weighting them with
     * the plain OTF again would deconvolve twice).
     */
    private double dataOtf(double fx, double fy) {
        double o = optics.otf(fx, fy);
        return filters.scheme().rlIn() ? RichardsonLucy.linearTransfer(o, filters.rlSteps()) : o;
    }

    /** Optical-sectioning notch around a band's own origin: 1 - strength exp(-4 ln2 d^2 / FWHM^2), d in 1/um. */
    private double notch(double fx, double fy) {
        double dUm = optics.toPerUm(Math.sqrt(fx * fx + fy * fy));
        double fwhm = filters.attFwhm();
        return 1 - filters.attStrength() * Math.exp(-4 * Math.log(2) * dUm * dUm / (fwhm * fwhm));
    }

    /**
     * Sum over all bands of (weighted OTF) x (band OTF) at each 2x-grid frequency: the Wiener
     * denominator without w^2. With attenuation this keeps the in-focus transfer flat (the notch
     * enters once, as a weight) while the unmodulated out-of-focus light, present only in the zero
     * order near its origin, is weighted down.
     */
    float[] denominator() {
        float[] den = new float[w2 * h2];
        int nA = params.nAngles();
        for (int v = 0; v < h2; v++) {
            double gy = Fft2D.signedIndex(v, h2) / (double) hp;
            for (int u = 0; u < w2; u++) {
                double gx = Fft2D.signedIndex(u, w2) / (double) wp;
                double s = nA * weightedOtf(gx, gy) * dataOtf(gx, gy);
                for (int a = 0; a < nA; a++) {
                    AngleParameters ap = params.angle(a);
                    double px = gx + ap.kx(), py = gy + ap.ky(), mx = gx - ap.kx(), my = gy - ap.ky();
                    s += weightedOtf(px, py) * dataOtf(px, py) + weightedOtf(mx, my) * dataOtf(mx, my);
                }
                den[v * w2 + u] = (float) s;
            }
        }
        return den;
    }

    /**
     * @throws IllegalArgumentException when the parameters don't fit the field (angle count, phases)
     */
    public static ReconstructionPlan create(int width, int height, Optics optics, IlluminationParameters params, FilterSettings filters) {
        if (width < 64 || height < 64)
            throw new IllegalArgumentException("field is " + width + "x" + height + " px; SIM needs at least 64x64 px");
        return new ReconstructionPlan(width, height, optics, params, filters, null, null);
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
        float[] den = sameWeights ? keptDenominator.get() : null;
        float[][] bandOtf = den != null ? keptBandOtf.get() : null;
        return new ReconstructionPlan(width, height, optics, params, f, den, bandOtf);
    }

    /** The output filter on the 2x grid (FFT order), for tests. */
    float[] outputFilter() { return outputFilter(denominator()); }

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
