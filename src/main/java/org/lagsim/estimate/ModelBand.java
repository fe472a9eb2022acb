package org.lagsim.estimate;

import org.lagsim.fourier.Fft2D;
import org.lagsim.fourier.Spectra;

/**
 * The +1 band a pattern at k would give, made from the zero order the way the microscope makes
 * it, for the refinement-bias model: the object (the mean image deconvolved by the OTF) moved by k
 * and blurred again, then windowed like the data. The data's band is windowed after the pattern
 * moved it and the OTF blurred it; moving the windowed zero order instead (the older model) puts
 * the window's spread under the wrong OTF weight, which left a radial bias of about 0.03 raw bins
 * at 128 px (100X TIRF, the same at every photon count).
 *
 * <p>The mean image is first split into a periodic and a smooth part (Moisan's periodic-plus-smooth
 * decomposition): the border jumps of the raw crop would otherwise streak its spectrum along the
 * axes, and the OTF ratio would amplify the streaks where the OTF is small. The moved band is then
 * e^{2 pi i k.x} times the inverse transform of P(f) H(f + k) / H(f) on the crop's own grid, exact
 * for an object that repeats with the crop's period.
 */
final class ModelBand {
    private final EstimationSpectra sp;
    private final int cw, ch;
    private final float[] p;   // spectrum of the periodic part of the background-free mean image, cw x ch
    private final float[] h;   // OTF on the crop's grid
    private final float[] win; // the data's window

    ModelBand(EstimationSpectra sp, double background) {
        this.sp = sp;
        cw = sp.cw;
        ch = sp.ch;
        float[] mean = new float[cw * ch];
        int planes = sp.frame.nPlanes();
        for (int i = 0; i < planes; i++) {
            float[] src = sp.frame.plane(i);
            for (int y = 0; y < ch; y++)
                for (int x = 0; x < cw; x++) mean[y * cw + x] += (float) ((src[(y + sp.y0) * sp.frame.width() + x + sp.x0] - background) / planes);
        }
        p = periodicSpectrum(mean, cw, ch);
        win = Spectra.edgeWindow(cw, ch);
        h = new float[cw * ch];
        java.util.stream.IntStream.range(0, ch).parallel().forEach(v -> {
            for (int u = 0; u < cw; u++) h[v * cw + u] = (float) sp.optics.otf(Spectra.frequency(u, cw), Spectra.frequency(v, ch));
        });
    }

    /** The estimation spectra this model belongs to. */
    EstimationSpectra spectra() { return sp; }

    /**
     * The spectrum (w x h, interleaved) of the periodic part of a real w x h image: the image's
     * spectrum minus that of the smooth image whose discrete Laplacian equals the border jumps.
     */
    static float[] periodicSpectrum(float[] img, int w, int h) {
        float[] c = new float[2 * w * h], b = new float[2 * w * h];
        for (int i = 0; i < w * h; i++) c[2 * i] = img[i];
        for (int x = 0; x < w; x++) {
            float d = img[(h - 1) * w + x] - img[x];
            b[2 * x] += d;
            b[2 * ((h - 1) * w + x)] -= d;
        }
        for (int y = 0; y < h; y++) {
            float d = img[y * w + w - 1] - img[y * w];
            b[2 * (y * w)] += d;
            b[2 * (y * w + w - 1)] -= d;
        }
        Fft2D.of(w, h).forward(c);
        Fft2D.of(w, h).forward(b);
        double[] cx = new double[w];
        for (int u = 0; u < w; u++) cx[u] = 2 * Math.cos(2 * Math.PI * u / w);
        for (int v = 0; v < h; v++) {
            double cy = 2 * Math.cos(2 * Math.PI * v / h);
            for (int u = 0; u < w; u++) {
                if (u == 0 && v == 0) continue;
                double den = cx[u] + cy - 4;
                int i = 2 * (v * w + u);
                c[i] -= (float) (b[i] / den);
                c[i + 1] -= (float) (b[i + 1] / den);
            }
        }
        return c;
    }

    /** The modelled +1 band for a pattern at (kx, ky) cycles/px, on the estimation's raw grid (n x m spectrum), windowed like the data. */
    float[] plusBand(double kx, double ky) {
        float[] s = new float[2 * cw * ch];
        for (int v = 0; v < ch; v++) {
            double fy = Spectra.frequency(v, ch);
            for (int u = 0; u < cw; u++) {
                int i = v * cw + u;
                double h0 = h[i];
                if (h0 <= ZeroOrderTemplates.OTF_MASK) continue;
                double g = sp.optics.otf(Spectra.frequency(u, cw) + kx, fy + ky) / h0;
                s[2 * i] = (float) (p[2 * i] * g);
                s[2 * i + 1] = (float) (p[2 * i + 1] * g);
            }
        }
        Fft2D.of(cw, ch).inverse(s);
        float[] out = new float[2 * sp.n * sp.m];
        // e^{2 pi i k.x} as the product of its x and y parts: cos and sin per row and column, not per pixel.
        double[] rx = new double[cw], ix = new double[cw];
        for (int x = 0; x < cw; x++) { rx[x] = Math.cos(2 * Math.PI * kx * x); ix[x] = Math.sin(2 * Math.PI * kx * x); }
        for (int y = 0; y < ch; y++) {
            double ry = Math.cos(2 * Math.PI * ky * y), iy = Math.sin(2 * Math.PI * ky * y);
            for (int x = 0; x < cw; x++) {
                double w = win[y * cw + x];
                double cr = (rx[x] * ry - ix[x] * iy) * w, ci = (rx[x] * iy + ix[x] * ry) * w;
                int i = 2 * (y * cw + x), o = 2 * (y * sp.n + x);
                out[o] = (float) (s[i] * cr - s[i + 1] * ci);
                out[o + 1] = (float) (s[i] * ci + s[i + 1] * cr);
            }
        }
        Fft2D.of(sp.n, sp.m).forward(out);
        return out;
    }
}
