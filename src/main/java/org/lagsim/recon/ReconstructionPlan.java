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

    private ReconstructionPlan(int width, int height, Optics optics, IlluminationParameters params, FilterSettings filters, float[] den) {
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
        path = new FramePath(this, outputFilter(den), rlIn, rlOut);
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
        float[] denOff = studyFlat && filters.attenuation() ? denominator(false) : null;
        if (denOff != null) unit = (denOff[0] + w2p) / denOff[0];
        for (int v = 0; v < h2; v++) {
            double gy = Fft2D.signedIndex(v, h2) / (double) hp;
            for (int u = 0; u < w2; u++) {
                double gx = Fft2D.signedIndex(u, w2) / (double) wp;
                double r = Math.sqrt(gx * gx + gy * gy) / apoRadius;
                double apo = r >= 1 ? 0 : Math.pow(1 - r, exponent);
                int i = v * w2 + u;
                double wf = denOff == null ? w2p : den[i] > 0 ? w2p * den[i] / denOff[i] : w2p;
                outputFilter[i] = (float) (unit * apo / (den[i] + wf));
            }
        }
        return outputFilter;
    }

    /**
     * OTF used to weight a band at detection frequency (fx, fy) cycles/px: the detection OTF, times
     * the optical-sectioning notch around the band's own origin when OTF attenuation is on.
     */
    double weightedOtf(double fx, double fy, boolean shifted) {
        double o = dataOtf(fx, fy);
        if (o == 0 || !filters.attenuation()) return o;
        return o * notch(fx, fy, shifted);
    }

    private double w(double fx, double fy, boolean shifted, boolean notched) {
        return notched ? weightedOtf(fx, fy, shifted) : dataOtf(fx, fy);
    }

    // STUDY knobs (temporary)
    static volatile boolean studyFlat = false;
    static volatile double studyGain = 1;
    static volatile double studyPower = 1, studyZeroFwhm = 1, studyShiftFwhm = 1, studyShiftStrength = -1;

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
    private double notch(double fx, double fy, boolean shifted) {
        double dUm = optics.toPerUm(Math.sqrt(fx * fx + fy * fy));
        double fwhm = filters.attFwhm() * (shifted ? studyShiftFwhm : studyZeroFwhm);
        double a = shifted && studyShiftStrength >= 0 ? studyShiftStrength : filters.attStrength();
        return 1 - a * Math.exp(-Math.log(2) * Math.pow(4 * dUm * dUm / (fwhm * fwhm), studyPower));
    }

    /**
     * Sum over all bands of (weighted OTF) x (band OTF) at each 2x-grid frequency: the Wiener
     * denominator without w^2. With attenuation this keeps the in-focus transfer flat (the notch
     * enters once, as a weight) while the unmodulated out-of-focus light, present only in the zero
     * order near its origin, is weighted down.
     */
    float[] denominator() { return denominator(filters.attenuation()); }

    float[] denominator(boolean notched) {
        float[] den = new float[w2 * h2];
        int nA = params.nAngles();
        for (int v = 0; v < h2; v++) {
            double gy = Fft2D.signedIndex(v, h2) / (double) hp;
            for (int u = 0; u < w2; u++) {
                double gx = Fft2D.signedIndex(u, w2) / (double) wp;
                double s = nA * w(gx, gy, false, notched) * dataOtf(gx, gy);
                for (int a = 0; a < nA; a++) {
                    AngleParameters ap = params.angle(a);
                    double px = gx + ap.kx(), py = gy + ap.ky(), mx = gx - ap.kx(), my = gy - ap.ky();
                    s += w(px, py, true, notched) * dataOtf(px, py) + w(mx, my, true, notched) * dataOtf(mx, my);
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
        return new ReconstructionPlan(width, height, optics, params, filters, null);
    }

    /**
     * A plan for other filter settings on the same field, optics and parameters. The Wiener
     * denominator depends on the band weights only (attenuation, RL in), not on the Wiener
     * parameter, the apodisation or RL out, so a change of those alone reuses it: the Parameter
     * chooser's usual test then costs a fraction of a new plan.
     */
    public ReconstructionPlan withFilters(FilterSettings f) {
        if (f.equals(filters)) return this;
        boolean sameWeights = f.attenuation() == filters.attenuation()
                && (!f.attenuation() || f.attStrength() == filters.attStrength() && f.attFwhm() == filters.attFwhm())
                && f.scheme().rlIn() == filters.scheme().rlIn()
                && (!f.scheme().rlIn() || f.rlSteps() == filters.rlSteps());
        return new ReconstructionPlan(width, height, optics, params, f, sameWeights ? keptDenominator.get() : null);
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
