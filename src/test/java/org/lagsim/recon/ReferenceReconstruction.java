package org.lagsim.recon;

import org.jtransforms.fft.DoubleFFT_2D;
import org.lagsim.fourier.Fft2D;
import org.lagsim.fourier.Spectra;
import org.lagsim.model.AngleParameters;
import org.lagsim.model.BandSeparation;
import org.lagsim.model.IlluminationParameters;
import org.lagsim.model.SimFrame;
import org.lagsim.optics.Optics;

/**
 * The per-frame reconstruction as it was before the fast path, written the plain way in double
 * precision with full complex transforms: background, equal angle totals, smooth padding, RL in
 * per plane, real-space band separation, sub-bin ramp, raw FFT, weighted placement on the 2x grid,
 * the -1 band as the conjugate mirror, the output filter times 4, the 2x inverse, its real part,
 * RL out, crop. It takes the plan's precomputed per-bin quantities (band weights, output filter,
 * denominator) so it tests the per-frame path alone; the plan's fast path must agree with it.
 */
final class ReferenceReconstruction {
    private ReferenceReconstruction() {}

    static float[] reconstruct(ReconstructionPlan plan, SimFrame frame, double background) {
        int width = plan.width(), height = plan.height();
        int wp = Spectra.paddedSize(width), hp = Spectra.paddedSize(height), w2 = 2 * wp, h2 = 2 * hp;
        IlluminationParameters params = plan.parameters();
        FilterSettings filters = plan.filters();
        Optics optics = plan.optics();
        int nA = params.nAngles(), nP = frame.nPhases();
        double[][] raw = preprocess(frame, background, wp, hp, filters, optics);
        double[] plus = new double[2 * w2 * h2];
        double[] zero = new double[2 * wp * hp];
        for (int a = 0; a < nA; a++) {
            AngleParameters ap = params.angle(a);
            BandSeparation sep = BandSeparation.forPhases(ap.phases());
            double kxBins = ap.kx() * wp, kyBins = ap.ky() * hp;
            int ix = (int) Math.round(kxBins), iy = (int) Math.round(kyBins);
            double dx = kxBins - ix, dy = kyBins - iy;
            double[] buf = new double[2 * wp * hp];
            for (int p = 0; p < nP; p++) {
                double[] d = raw[a * nP + p];
                for (int i = 0; i < wp * hp; i++) {
                    zero[2 * i] += sep.zero(p) * d[i];
                    buf[2 * i] += sep.plusRe(p) * d[i];
                    buf[2 * i + 1] += sep.plusIm(p) * d[i];
                }
            }
            for (int y = 0; y < hp; y++)
                for (int x = 0; x < wp; x++) {
                    double ph = -2 * Math.PI * (dx * x / wp + dy * y / hp);
                    int i = y * wp + x;
                    double br = buf[2 * i], bi = buf[2 * i + 1], c = Math.cos(ph), s = Math.sin(ph);
                    buf[2 * i] = br * c - bi * s;
                    buf[2 * i + 1] = br * s + bi * c;
                }
            new DoubleFFT_2D(hp, wp).complexForward(buf);
            double mu = ap.modulation() / 2;
            for (int v = 0; v < hp; v++)
                for (int u = 0; u < wp; u++) {
                    double o = plan.weightedOtf(Spectra.frequency(u, wp) + dx / wp, Spectra.frequency(v, hp) + dy / hp);
                    if (o == 0) continue;
                    int du = Fft2D.binOf(Fft2D.signedIndex(u, wp) - ix, w2), dv = Fft2D.binOf(Fft2D.signedIndex(v, hp) - iy, h2);
                    int s = 2 * (v * wp + u), t = 2 * (dv * w2 + du);
                    plus[t] += o / mu * buf[s];
                    plus[t + 1] += o / mu * buf[s + 1];
                }
        }
        new DoubleFFT_2D(hp, wp).complexForward(zero);
        double[] spec = new double[2 * w2 * h2];
        for (int v = 0; v < h2; v++)
            for (int u = 0; u < w2; u++) {
                int i = 2 * (v * w2 + u), m = 2 * (((h2 - v) % h2) * w2 + (w2 - u) % w2);
                spec[i] = plus[i] + plus[m];
                spec[i + 1] = plus[i + 1] - plus[m + 1];
            }
        for (int v = 0; v < hp; v++)
            for (int u = 0; u < wp; u++) {
                double o = plan.weightedOtf(Spectra.frequency(u, wp), Spectra.frequency(v, hp));
                if (o == 0) continue;
                int t = 2 * (Fft2D.binOf(Fft2D.signedIndex(v, hp), h2) * w2 + Fft2D.binOf(Fft2D.signedIndex(u, wp), w2));
                spec[t] += o * zero[2 * (v * wp + u)];
                spec[t + 1] += o * zero[2 * (v * wp + u) + 1];
            }
        float[] filter = plan.outputFilter();
        for (int i = 0; i < w2 * h2; i++) {
            spec[2 * i] *= 4 * filter[i];
            spec[2 * i + 1] *= 4 * filter[i];
        }
        new DoubleFFT_2D(h2, w2).complexInverse(spec, true);
        double[] full = new double[w2 * h2];
        for (int i = 0; i < full.length; i++) full[i] = spec[2 * i];
        if (filters.scheme().rlOut()) {
            float[] den = plan.denominator();
            double[] otf = new double[den.length];
            for (int i = 0; i < otf.length; i++) otf[i] = den[i] / (double) den[0];
            full = richardsonLucy(full, otf, w2, h2, filters.rlSteps());
        }
        int ow = 2 * width, oh = 2 * height;
        float[] out = new float[ow * oh];
        for (int y = 0; y < oh; y++)
            for (int x = 0; x < ow; x++) out[y * ow + x] = (float) full[y * w2 + x];
        return out;
    }

    private static double[][] preprocess(SimFrame frame, double background, int wp, int hp, FilterSettings filters, Optics optics) {
        int w = frame.width(), h = frame.height(), nA = frame.nAngles(), nP = frame.nPhases();
        double[] angleSum = new double[nA];
        for (int a = 0; a < nA; a++)
            for (int p = 0; p < nP; p++)
                for (float v : frame.plane(a, p)) angleSum[a] += v - background;
        double mean = 0;
        for (double s : angleSum) mean += s / nA;
        double[] rlOtf = null;
        if (filters.scheme().rlIn()) {
            rlOtf = new double[wp * hp];
            for (int v = 0; v < hp; v++)
                for (int u = 0; u < wp; u++) rlOtf[v * wp + u] = optics.otf(Spectra.frequency(u, wp), Spectra.frequency(v, hp));
        }
        double[][] out = new double[frame.nPlanes()][];
        for (int a = 0; a < nA; a++) {
            double scale = angleSum[a] > 0 && mean > 0 ? mean / angleSum[a] : 1;
            for (int p = 0; p < nP; p++) {
                float[] src = frame.plane(a, p);
                double[] d = new double[src.length];
                for (int i = 0; i < d.length; i++) d[i] = (src[i] - background) * scale;
                double[] pd = padSmooth(d, w, h, wp, hp);
                out[a * nP + p] = rlOtf != null ? richardsonLucy(pd, rlOtf, wp, hp, filters.rlSteps()) : pd;
            }
        }
        return out;
    }

    /**
     * The smooth periodic continuation: along an axis with a margin, a raised-cosine blend from the
     * last value back to the first fills it; along an axis without, the 8 outer values on each side
     * fade towards the mean of the two edge values. x first, then y.
     */
    static double[] padSmooth(double[] img, int w, int h, int wp, int hp) {
        double[] out = new double[wp * hp];
        for (int y = 0; y < h; y++) {
            double[] row = new double[w];
            System.arraycopy(img, y * w, row, 0, w);
            double[] p = smooth1d(row, wp);
            System.arraycopy(p, 0, out, y * wp, wp);
        }
        for (int x = 0; x < wp; x++) {
            double[] col = new double[h];
            for (int y = 0; y < h; y++) col[y] = out[y * wp + x];
            double[] p = smooth1d(col, hp);
            for (int y = 0; y < hp; y++) out[y * wp + x] = p[y];
        }
        return out;
    }

    private static double[] smooth1d(double[] v, int np) {
        int n = v.length, m = np - n;
        double[] out = java.util.Arrays.copyOf(v, np);
        double first = v[0], last = v[n - 1];
        if (m > 0) {
            for (int i = 0; i < m; i++) {
                double s = 0.5 - 0.5 * Math.cos(Math.PI * (i + 1.0) / (m + 1.0));
                out[n + i] = (1 - s) * last + s * first;
            }
        } else {
            double target = (first + last) / 2;
            for (int d = 0; d < Math.min(8, n / 2); d++) {
                double s = 0.5 + 0.5 * Math.cos(Math.PI * (d + 0.5) / 8);
                out[d] += s * (target - out[d]);
                out[n - 1 - d] += s * (target - out[n - 1 - d]);
            }
        }
        return out;
    }

    /** e &lt;- e * H conv (d / H conv e) from e = d, with the positivity floor of {@link RichardsonLucy}. */
    static double[] richardsonLucy(double[] image, double[] otf, int w, int h, int steps) {
        int n = w * h;
        double sum = 0;
        for (double v : image) sum += v;
        double floor = Math.max(Math.abs(sum) / n * RichardsonLucy.FLOOR_RELATIVE_TO_MEAN, Float.MIN_NORMAL);
        double[] data = new double[n];
        for (int i = 0; i < n; i++) data[i] = Math.max(image[i], floor);
        double[] e = data.clone();
        for (int s = 0; s < steps; s++) {
            double[] c = convolve(e, otf, w, h);
            for (int i = 0; i < n; i++) c[i] = data[i] / Math.max(c[i], floor);
            c = convolve(c, otf, w, h);
            for (int i = 0; i < n; i++) e[i] = Math.max(e[i] * c[i], floor);
        }
        return e;
    }

    private static double[] convolve(double[] img, double[] otf, int w, int h) {
        double[] c = new double[2 * img.length];
        for (int i = 0; i < img.length; i++) c[2 * i] = img[i];
        DoubleFFT_2D fft = new DoubleFFT_2D(h, w);
        fft.complexForward(c);
        for (int i = 0; i < otf.length; i++) {
            c[2 * i] *= otf[i];
            c[2 * i + 1] *= otf[i];
        }
        fft.complexInverse(c, true);
        double[] out = new double[img.length];
        for (int i = 0; i < out.length; i++) out[i] = c[2 * i];
        return out;
    }
}
