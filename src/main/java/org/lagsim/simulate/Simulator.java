package org.lagsim.simulate;

import org.lagsim.fourier.Fft2D;
import org.lagsim.model.AngleParameters;
import org.lagsim.model.IlluminationParameters;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import java.util.stream.IntStream;

/**
 * Makes raw 2-beam SIM stacks from a known object with physics that shares none of the
 * reconstruction's shortcuts: each image is formed on a grid s times finer than the camera's
 * (s = 4 up to 256 px, 3 up to 512, 2 above), the illumination 1 + m cos(2 pi k.x + phase) is
 * evaluated at every fine sample's exact position, the product is blurred with the ideal
 * circular-pupil OTF computed here from its formula, each camera pixel averages its s x s fine
 * samples, and Poisson shot noise, Gaussian read noise, gain and offset follow. The 2x-grid truth
 * is rendered separately from the same continuous object (exact pixel-area integrals), not
 * resampled from the fine grid.
 */
public final class Simulator {
    private Simulator() {}

    public static SimulatedStack simulate(SimulationSettings s) {
        Random rnd = new Random(s.seed());
        IlluminationParameters params = drawParameters(s, rnd);
        double[] view = s.objectView();
        Scene scene = Scene.random(s, s.objectSeed() == null ? rnd : new Random(s.objectSeed()), 1000 / s.pixelNm())
                .viewed(view[0], view[1], view[2], (s.width() - 1) / 2.0, (s.height() - 1) / 2.0);
        // The haze comes from everywhere, also from beyond the field: draw it over the whole padded grid.
        Scene oofScene = s.outOfFocusFraction() > 0 ? Scene.random(s, rnd, 0.5 * Math.max(s.width(), s.height())) : null;
        double driftDir = rnd.nextDouble() * 2 * Math.PI;

        Former former = new Former(s, params);
        int w = s.width(), h = s.height(), nPlanes = 3 * s.nAngles();
        boolean moving = s.driftNmPerFrame() > 0 || s.bleachPerFrame() > 0;

        double[] oofRaw = new double[w * h];
        float[] oof2x = new float[4 * w * h];
        if (oofScene != null) former.outOfFocus(oofScene, oofRaw, oof2x);
        // Defocused layers draw their objects from generators of their own, so a seed's stack without layers is unchanged.
        Layer[] layers = new Layer[s.layerCount()];
        for (int i = 0; i < layers.length; i++) {
            Scene layerScene = Scene.random(s, new Random(s.seed() * 0x9E3779B97F4A7C15L + 0x632BE59BD9B4E019L * (i + 1)), 0.5 * Math.max(w, h));
            layers[i] = former.defocusedLayer(layerScene, new DefocusOtf(s.na(), s.immersionIndex(), s.emissionNm(), 1000 * s.layerDefocusUm(i)), s.layerStrength(i));
        }
        double[][] haze = null;

        float[] fixedPattern = fixedPattern(s);
        float[][] raw = new float[nPlanes * s.frames()][];
        List<float[]> truths = new ArrayList<>();
        double scale = Double.NaN;
        float[] wfRaw = null;
        Formed formed = null;
        for (int t = 0; t < s.frames(); t++) {
            double shift = t * s.driftNmPerFrame() / s.pixelNm();
            double dx = shift * Math.cos(driftDir), dy = shift * Math.sin(driftDir);
            double brightness = Math.pow(1 - s.bleachPerFrame(), t);
            if (formed == null || moving) {
                formed = former.form(scene, dx, dy, brightness, -1);
                if (t == 0) {
                    // Photon scale from frame 0, so bleaching shows as fewer photons later on.
                    scale = s.peakPhotons() / formed.maxInFocus;
                    if (oofScene != null) scaleOutOfFocus(formed.widefield, oofRaw, oof2x, s.outOfFocusFraction());
                    haze = haze(formed.widefield, oofRaw, oof2x, layers, nPlanes);
                    wfRaw = new float[w * h];
                    for (int i = 0; i < wfRaw.length; i++) wfRaw[i] = (float) (scale * formed.widefield[i]);
                }
                truths.add(scene.render(0, 0, 0.5, 2 * w, 2 * h, dx, dy, brightness * scale));
            }
            for (int p = 0; p < nPlanes; p++) {
                int g = t * nPlanes + p;
                double[] plane = formed.planes[p];
                if (s.driftNmPerPlane() > 0) {
                    double d = g * s.driftNmPerPlane() / s.pixelNm();
                    plane = former.form(scene, dx + d * Math.cos(driftDir), dy + d * Math.sin(driftDir), brightness, p / 3).planes[p];
                }
                // Angle brightness and per-exposure bleaching scale the light of this exposure, haze included.
                double light = s.angleBrightness(p / 3) * Math.pow(1 - s.bleachPerPlane(), g);
                raw[g] = camera(plane, haze[p], fixedPattern, scale * light, s, rnd);
            }
        }
        float[] oofRawPhotons = new float[w * h];
        for (int i = 0; i < oofRawPhotons.length; i++) oofRawPhotons[i] = (float) (scale * oofRaw[i]);
        for (int i = 0; i < oof2x.length; i++) oof2x[i] = (float) (scale * oof2x[i]);
        float[][] hazePhotons = new float[nPlanes][];
        for (int p = 0; p < nPlanes; p++) {
            hazePhotons[p] = new float[w * h];
            for (int i = 0; i < w * h; i++) hazePhotons[p][i] = (float) (scale * haze[p][i]);
        }
        return new SimulatedStack(s, raw, params, truths, oof2x, oofRawPhotons, wfRaw, hazePhotons);
    }

    /** True k-vectors, phases and modulations: nominal directions plus a random offset, random phase offsets. */
    static IlluminationParameters drawParameters(SimulationSettings s, Random rnd) {
        double[] dirs = s.directionsDeg();
        double[][] explicit = s.phases();
        List<AngleParameters> angles = new ArrayList<>();
        for (int a = 0; a < dirs.length; a++) {
            double deg = dirs[a] + s.directionJitterDeg() * (2 * rnd.nextDouble() - 1);
            double th = Math.toRadians(deg);
            double[] ph;
            if (explicit != null) {
                ph = explicit[a];
            } else {
                double p0 = 2 * Math.PI * rnd.nextDouble();
                ph = AngleParameters.equidistantPhases(p0, 3);
                for (int n = 0; n < 3; n++) ph[n] += s.phaseStepErrorRad() * (2 * rnd.nextDouble() - 1);
            }
            double k = s.kCyclesPerPx() * s.kFactor(a);
            angles.add(new AngleParameters(k * Math.cos(th), k * Math.sin(th), ph, s.modulation(a)));
        }
        return new IlluminationParameters(angles);
    }

    /**
     * What the out-of-focus light adds to each plane of a frame: the far-defocus layer (the same in
     * every plane) plus every defocused layer's own modulated planes, each layer scaled so that its
     * light under uniform illumination is its strength times the in-focus light. Adds the layers'
     * uniform-illumination images to oofRaw and their defocused images to oof2x.
     */
    private static double[][] haze(double[] inFocusWf, double[] oofRaw, float[] oof2x, Layer[] layers, int nPlanes) {
        double[][] planes = new double[nPlanes][];
        if (layers.length == 0) {
            java.util.Arrays.fill(planes, oofRaw);
            return planes;
        }
        double sIn = 0;
        for (double v : inFocusWf) sIn += v;
        double[] far = oofRaw.clone();
        for (int p = 0; p < nPlanes; p++) planes[p] = far.clone();
        for (Layer l : layers) {
            double sL = 0;
            for (double v : l.widefield) sL += v;
            if (!(sL > 0)) continue;
            double f = l.strength * sIn / sL;
            for (int p = 0; p < nPlanes; p++) {
                double[] lp = l.planes[p], out = planes[p];
                for (int i = 0; i < out.length; i++) out[i] += f * lp[i];
            }
            for (int i = 0; i < oofRaw.length; i++) oofRaw[i] += f * l.widefield[i];
            for (int i = 0; i < oof2x.length; i++) oof2x[i] += (float) (f * l.image2x[i]);
        }
        return planes;
    }

    private static void scaleOutOfFocus(double[] inFocusWf, double[] oofRaw, float[] oof2x, double fraction) {
        double sIn = 0, sOof = 0;
        for (double v : inFocusWf) sIn += v;
        for (double v : oofRaw) sOof += v;
        if (sOof <= 0) return;
        double f = fraction * sIn / sOof;
        for (int i = 0; i < oofRaw.length; i++) oofRaw[i] *= f;
        for (int i = 0; i < oof2x.length; i++) oof2x[i] *= f;
    }

    /**
     * The camera's own offset pattern, the same in every exposure, or null without one. Drawn from its
     * own generator, so adding it leaves the rest of a seed's stack unchanged.
     */
    private static float[] fixedPattern(SimulationSettings s) {
        if (s.fixedPatternAdu() == 0 && s.columnPatternAdu() == 0) return null;
        Random r = new Random(~s.seed());
        int w = s.width(), h = s.height();
        double[] column = new double[w];
        for (int x = 0; x < w; x++) column[x] = s.columnPatternAdu() * r.nextGaussian();
        float[] f = new float[w * h];
        for (int i = 0; i < f.length; i++) f[i] = (float) (column[i % w] + s.fixedPatternAdu() * r.nextGaussian());
        return f;
    }

    /** One camera exposure: photons to electrons (Poisson) plus read noise, times gain, plus offset (and fixed pattern), rounded to ADU. */
    private static float[] camera(double[] plane, double[] oof, float[] fixedPattern, double scale, SimulationSettings s, Random rnd) {
        float[] out = new float[plane.length];
        double gain = s.gain(), read = s.readNoise(), offset = s.offset();
        for (int i = 0; i < out.length; i++) {
            double mean = Math.max(0, scale * (plane[i] + oof[i]));
            double e = poisson(mean, rnd) + read * rnd.nextGaussian();
            out[i] = (float) Math.max(0, Math.rint(e * gain + offset + (fixedPattern == null ? 0 : fixedPattern[i])));
        }
        return out;
    }

    /** Knuth's multiplication method for small means, the normal approximation above 30. */
    static double poisson(double mean, Random rnd) {
        if (mean <= 0) return 0;
        if (mean > 30) return Math.max(0, Math.rint(mean + Math.sqrt(mean) * rnd.nextGaussian()));
        double limit = Math.exp(-mean), p = rnd.nextDouble();
        int k = 0;
        while (p > limit) {
            p *= rnd.nextDouble();
            k++;
        }
        return k;
    }

    /** Noise-free planes of one frame in photon-free units, and what the photon scale needs. */
    private static final class Formed {
        final double[][] planes;
        final double[] widefield;
        final double maxInFocus;

        Formed(double[][] planes, double[] widefield, double maxInFocus) {
            this.planes = planes;
            this.widefield = widefield;
            this.maxInFocus = maxInFocus;
        }
    }

    /** One defocused layer before scaling: its planes, its uniform-illumination image, its image on the 2x grid. */
    private static final class Layer {
        final double strength;
        final double[][] planes;
        final double[] widefield;
        final float[] image2x;

        Layer(double strength, double[][] planes, double[] widefield, float[] image2x) {
            this.strength = strength;
            this.planes = planes;
            this.widefield = widefield;
            this.image2x = image2x;
        }
    }

    private static final int PAD_RAW_PX = 24;

    /** Image formation on the padded fine grid. */
    private static final class Former {
        private final SimulationSettings s;
        private final IlluminationParameters params;
        private final int w, h, ss, fw, fh, pw, ph;
        private final float[] otf;

        Former(SimulationSettings s, IlluminationParameters params) {
            this.s = s;
            this.params = params;
            w = s.width();
            h = s.height();
            ss = s.supersampling();
            fw = w * ss;
            fh = h * ss;
            // A band of zeros keeps the FFT's wrap-around from folding light across the edges. With an
            // Airy radius of at most 4 raw px, light folded across a 24 px gap is the PSF's far tail (about
            // 2 % of the light, spread over thousands of pixels); a fixed 25 % would make the 512 px grid
            // 1920 instead of 1620 samples and the simulation about 2x slower.
            pw = Fft2D.smoothSize(fw + PAD_RAW_PX * ss);
            ph = Fft2D.smoothSize(fh + PAD_RAW_PX * ss);
            otf = idealOtf(pw, ph, s.optics().cutoffCyclesPerPx() / ss);
        }

        /** Ideal incoherent OTF 2/pi (acos r - r sqrt(1 - r^2)) of a circular pupil, on the FFT grid. */
        static float[] idealOtf(int pw, int ph, double cutoffPerFinePx) {
            float[] o = new float[pw * ph];
            for (int v = 0; v < ph; v++) {
                double fy = Fft2D.signedIndex(v, ph) / (double) ph;
                for (int u = 0; u < pw; u++) {
                    double fx = Fft2D.signedIndex(u, pw) / (double) pw;
                    double r = Math.sqrt(fx * fx + fy * fy) / cutoffPerFinePx;
                    o[v * pw + u] = r >= 1 ? 0f : (float) (2 / Math.PI * (Math.acos(r) - r * Math.sqrt(1 - r * r)));
                }
            }
            return o;
        }

        /** Raw coordinate of fine sample index k: fine samples tile each raw pixel s x s. */
        double fineCoord(int k) { return (k + 0.5) / ss - 0.5; }

        /** The planes of every angle, or with onlyAngle >= 0 only that angle's (the others stay null). */
        Formed form(Scene scene, double dx, double dy, double brightness, int onlyAngle) {
            float[] fine = scene.render(fineCoord(0), fineCoord(0), 1.0 / ss, fw, fh, dx, dy, brightness);
            int nA = params.nAngles();
            // Linearity: blur(obj (1 + m cos(theta + phi))) = blur(obj) + m Re(e^{i phi} blur(obj e^{i theta})),
            // so one unmodulated and one complex-modulated image per angle give every phase exactly.
            double[][] parts = new double[1 + 2 * nA][];
            IntStream.range(0, 1 + nA).parallel().forEach(job -> {
                if (job == 0) {
                    parts[0] = blurAndBin(fine, 0, 0)[0];
                } else if (onlyAngle < 0 || job - 1 == onlyAngle) {
                    AngleParameters a = params.angle(job - 1);
                    double[][] c = blurAndBin(fine, a.kx(), a.ky());
                    parts[2 * job - 1] = c[0];
                    parts[2 * job] = c[1];
                }
            });
            double[] wf = parts[0];
            double[][] planes = phasePlanes(parts, onlyAngle);
            double max = 0;
            for (double[] p : planes) if (p != null) for (double v : p) if (v > max) max = v;
            if (!(max > 0)) throw new IllegalArgumentException("the simulated field is empty: raise the bead or filament density");
            return new Formed(planes, wf, max);
        }

        /**
         * Blurs fine(x) e^{2 pi i k.x} (k in cycles per raw pixel, x the exact fine-sample position)
         * with the OTF and averages s x s fine samples per camera pixel; returns real and imaginary parts.
         */
        double[][] blurAndBin(float[] fine, double kx, double ky) {
            float[] c = blur(modulate(fine, fw, fh, kx, ky), otf);
            boolean modulated = kx != 0 || ky != 0;
            return new double[][] {bin(c, 0), modulated ? bin(c, 1) : null};
        }

        /** The padded complex grid c (in place) convolved with the PSF whose transfer function is given. */
        float[] blur(float[] c, float[] transfer) {
            Fft2D fft = Fft2D.of(pw, ph);
            fft.forward(c);
            for (int i = 0; i < transfer.length; i++) {
                c[2 * i] *= transfer[i];
                c[2 * i + 1] *= transfer[i];
            }
            fft.inverse(c);
            return c;
        }

        /** fine(x) e^{2 pi i k.x} on the padded complex grid, fine being nx x ny samples from the grid's origin. */
        float[] modulate(float[] fine, int nx, int ny, double kx, double ky) {
            float[] c = new float[2 * pw * ph];
            boolean modulated = kx != 0 || ky != 0;
            double[] cosX = new double[nx], sinX = new double[nx];
            for (int j = 0; j < nx; j++) {
                double a = 2 * Math.PI * kx * fineCoord(j);
                cosX[j] = Math.cos(a);
                sinX[j] = Math.sin(a);
            }
            for (int i = 0; i < ny; i++) {
                double b = 2 * Math.PI * ky * fineCoord(i), cb = Math.cos(b), sb = Math.sin(b);
                for (int j = 0; j < nx; j++) {
                    float v = fine[i * nx + j];
                    int q = 2 * (i * pw + j);
                    if (modulated) {
                        c[q] = (float) (v * (cosX[j] * cb - sinX[j] * sb));
                        c[q + 1] = (float) (v * (sinX[j] * cb + cosX[j] * sb));
                    } else {
                        c[q] = v;
                    }
                }
            }
            return c;
        }

        /**
         * A defocused layer: its object rendered over the whole padded grid (light from beyond the
         * field blurs in; the FFT's wrap-around brings it from the opposite side, like a layer that
         * goes on), multiplied by the same illumination as the focal plane, blurred with the defocused
         * OTF and binned: by linearity one unmodulated and one complex-modulated image per angle give
         * every phase, as in {@link #form}.
         */
        Layer defocusedLayer(Scene scene, DefocusOtf defocus, double strength) {
            float[] fine = scene.render(fineCoord(0), fineCoord(0), 1.0 / ss, pw, ph, 0, 0, 1);
            double cutoff = s.optics().cutoffCyclesPerPx() / ss;
            float[] lotf = new float[pw * ph];
            for (int v = 0; v < ph; v++) {
                double fy = Fft2D.signedIndex(v, ph) / (double) ph;
                for (int u = 0; u < pw; u++) {
                    double fx = Fft2D.signedIndex(u, pw) / (double) pw;
                    lotf[v * pw + u] = (float) defocus.at(Math.sqrt(fx * fx + fy * fy) / cutoff);
                }
            }
            int nA = params.nAngles();
            double[][] parts = new double[1 + 2 * nA][];
            float[][] image = new float[1][];
            IntStream.range(0, 1 + nA).parallel().forEach(job -> {
                double kx = job == 0 ? 0 : params.angle(job - 1).kx(), ky = job == 0 ? 0 : params.angle(job - 1).ky();
                float[] c = blur(modulate(fine, pw, ph, kx, ky), lotf);
                if (job == 0) {
                    parts[0] = bin(c, 0);
                    image[0] = c;
                } else {
                    parts[2 * job - 1] = bin(c, 0);
                    parts[2 * job] = bin(c, 1);
                }
            });
            double[] wf = parts[0];
            double[][] planes = phasePlanes(parts, -1);
            float[] img = image[0];
            float[] out2x = new float[4 * w * h];
            for (int i = 0; i < 2 * h; i++) {
                double fi = ss * (i / 2.0 + 0.5) - 0.5;
                for (int j = 0; j < 2 * w; j++) out2x[i * 2 * w + j] = (float) bilinear(img, ss * (j / 2.0 + 0.5) - 0.5, fi);
            }
            return new Layer(strength, planes, wf, out2x);
        }

        /**
         * Every phase of every angle (or with onlyAngle >= 0 only that angle's) from the unmodulated
         * image parts[0] and each angle's complex-modulated image (parts[2a + 1], parts[2a + 2]):
         * wf + m (cos(phase) re - sin(phase) im).
         */
        double[][] phasePlanes(double[][] parts, int onlyAngle) {
            int nA = params.nAngles();
            double[] wf = parts[0];
            double[][] planes = new double[3 * nA][];
            for (int a = 0; a < nA; a++) {
                if (onlyAngle >= 0 && a != onlyAngle) continue;
                AngleParameters ap = params.angle(a);
                double[] re = parts[2 * a + 1], im = parts[2 * a + 2];
                double m = s.patterned() ? ap.modulation() : 0;
                for (int n = 0; n < 3; n++) {
                    double c = m * Math.cos(ap.phase(n)), sn = m * Math.sin(ap.phase(n));
                    double[] p = new double[w * h];
                    for (int i = 0; i < p.length; i++) p[i] = wf[i] + c * re[i] - sn * im[i];
                    planes[3 * a + n] = p;
                }
            }
            return planes;
        }

        /** Camera integration: mean of the s x s fine samples of each raw pixel (part 0 real, 1 imaginary). */
        double[] bin(float[] c, int part) {
            double[] out = new double[w * h];
            double norm = 1.0 / (ss * ss);
            for (int i = 0; i < fh; i++) {
                int row = (i / ss) * w;
                for (int j = 0; j < fw; j++) out[row + j / ss] += c[2 * (i * pw + j) + part];
            }
            for (int i = 0; i < out.length; i++) out[i] *= norm;
            return out;
        }

        /**
         * The out-of-focus layer: its object blurred by a wide Gaussian (strong defocus), seen
         * through the in-focus OTF on the raw grid, and the Gaussian-blurred layer on the 2x grid.
         */
        void outOfFocus(Scene scene, double[] rawOut, float[] out2x) {
            // Rendered over the padded grid: wrapping around is harmless for a layer this smooth, and the field's edges stay lit.
            float[] fine = scene.render(fineCoord(0), fineCoord(0), 1.0 / ss, pw, ph, 0, 0, 1);
            float[] c = Fft2D.toComplex(fine);
            Fft2D fft = Fft2D.of(pw, ph);
            fft.forward(c);
            double sigmaFine = s.outOfFocusBlurNm() / s.pixelNm() * ss;
            for (int v = 0; v < ph; v++) {
                double fy = Fft2D.signedIndex(v, ph) / (double) ph;
                for (int u = 0; u < pw; u++) {
                    double fx = Fft2D.signedIndex(u, pw) / (double) pw;
                    float g = (float) Math.exp(-2 * Math.PI * Math.PI * sigmaFine * sigmaFine * (fx * fx + fy * fy));
                    int q = v * pw + u;
                    c[2 * q] *= g;
                    c[2 * q + 1] *= g;
                }
            }
            float[] seen = c.clone();
            for (int i = 0; i < otf.length; i++) {
                seen[2 * i] *= otf[i];
                seen[2 * i + 1] *= otf[i];
            }
            fft.inverse(seen);
            double[] r = bin(seen, 0);
            System.arraycopy(r, 0, rawOut, 0, r.length);
            fft.inverse(c);
            // The defocused layer is smooth, so bilinear sampling of the fine grid is exact enough for a 2x-grid truth.
            for (int i = 0; i < 2 * h; i++) {
                double fi = ss * (i / 2.0 + 0.5) - 0.5;
                for (int j = 0; j < 2 * w; j++) {
                    double fj = ss * (j / 2.0 + 0.5) - 0.5;
                    out2x[i * 2 * w + j] = (float) bilinear(c, fj, fi);
                }
            }
        }

        private double bilinear(float[] c, double fx, double fy) {
            fx = Math.max(0, Math.min(fw - 1, fx));
            fy = Math.max(0, Math.min(fh - 1, fy));
            int x0 = Math.min(fw - 2, (int) fx), y0 = Math.min(fh - 2, (int) fy);
            double ax = fx - x0, ay = fy - y0;
            double v00 = c[2 * (y0 * pw + x0)], v01 = c[2 * (y0 * pw + x0 + 1)];
            double v10 = c[2 * ((y0 + 1) * pw + x0)], v11 = c[2 * ((y0 + 1) * pw + x0 + 1)];
            return (1 - ay) * ((1 - ax) * v00 + ax * v01) + ay * ((1 - ax) * v10 + ax * v11);
        }
    }
}
