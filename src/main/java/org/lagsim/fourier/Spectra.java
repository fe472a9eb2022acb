package org.lagsim.fourier;

/**
 * Helpers for spectra on the FFT grid: frequencies of bins, zero-padding a spectrum onto the grid
 * of twice the size (which interpolates the image onto a 2x finer grid), and the transform size of
 * a field and its smooth periodic continuation onto that size.
 */
public final class Spectra {
    private Spectra() {}

    /**
     * A w x h window that is 1 inside and falls to 0 at the borders over max(6, n / 16) pixels
     * (raised cosine), so the field's borders do not streak a spectrum with a cross.
     */
    public static float[] edgeWindow(int w, int h) {
        float[] win = new float[w * h];
        double[] wx = edgeTaper(w), wy = edgeTaper(h);
        for (int y = 0; y < h; y++) for (int x = 0; x < w; x++) win[y * w + x] = (float) (wx[x] * wy[y]);
        return win;
    }

    static double[] edgeTaper(int len) {
        double[] t = new double[len];
        int edge = Math.max(6, len / 16);
        for (int i = 0; i < len; i++) {
            int d = Math.min(i, len - 1 - i);
            t[i] = d >= edge ? 1 : 0.5 - 0.5 * Math.cos(Math.PI * (d + 0.5) / edge);
        }
        return t;
    }

    /**
     * The spectra X and Y of two real images from the spectrum Z of x + i y (w x h, interleaved):
     * X(f) = (Z(f) + conj Z(-f)) / 2, Y(f) = (Z(f) - conj Z(-f)) / 2i.
     */
    public static float[][] splitPair(float[] z, int w, int h) {
        float[] x = new float[z.length], y = new float[z.length];
        for (int v = 0; v < h; v++) {
            int mv = (h - v) % h;
            for (int u = 0; u < w; u++) {
                int i = 2 * (v * w + u), j = 2 * (mv * w + (w - u) % w);
                float zr = z[i], zi = z[i + 1], cr = z[j], ci = -z[j + 1];
                x[i] = 0.5f * (zr + cr);
                x[i + 1] = 0.5f * (zi + ci);
                y[i] = 0.5f * (zi - ci);
                y[i + 1] = -0.5f * (zr - cr);
            }
        }
        return new float[][] {x, y};
    }

    /** Frequency of bin i of an axis of n bins, in cycles per sample. */
    public static double frequency(int i, int n) { return (double) Fft2D.signedIndex(i, n) / n; }

    /**
     * Copies an interleaved w x h spectrum into the centre (in signed-frequency terms) of a zeroed
     * 2w x 2h spectrum. Its inverse transform samples the same image at half-pixel spacing.
     */
    public static float[] zeroPadToDouble(float[] spec, int w, int h) {
        int w2 = 2 * w, h2 = 2 * h;
        float[] out = new float[2 * w2 * h2];
        for (int v = 0; v < h; v++) {
            int dv = Fft2D.binOf(Fft2D.signedIndex(v, h), h2);
            for (int u = 0; u < w; u++) {
                int du = Fft2D.binOf(Fft2D.signedIndex(u, w), w2);
                int s = 2 * (v * w + u), d = 2 * (dv * w2 + du);
                out[d] = spec[s];
                out[d + 1] = spec[s + 1];
            }
        }
        return out;
    }

    /**
     * Places a w x h image at the top-left of a wp x hp grid with its smooth periodic continuation
     * ({@link BorderSmoothing}), so the periodic image the FFT sees has no jump at its borders.
     */
    public static float[] padSmooth(float[] img, int w, int h, int wp, int hp) {
        BorderSmoothing b = new BorderSmoothing(w, h, wp, hp);
        float[] out = new float[wp * hp];
        for (int y = 0; y < h; y++) {
            System.arraycopy(img, y * w, out, y * wp, w);
            b.row(out, y * wp, 1);
        }
        b.columns(out, wp, wp);
        return out;
    }

    /**
     * Transform size for a field of n pixels: the field itself when n is a power of two (at least
     * 128), otherwise room for a smooth margin of about 4 %, at least 16 px, rounded up to a size
     * JTransforms handles well (2^a 3^b 5^c; e.g. 500 -> 540). Camera fields are often powers of
     * two, where JTransforms is much faster than on mixed sizes.
     */
    public static int paddedSize(int n) {
        if (n >= 128 && Integer.bitCount(n) == 1) return n;
        return Fft2D.smoothSize(n + Math.max(16, (int) Math.round(0.04 * n)));
    }
}
