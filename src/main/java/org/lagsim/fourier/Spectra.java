package org.lagsim.fourier;

/**
 * Helpers for spectra on the FFT grid: frequencies of bins, zero-padding a spectrum onto the grid
 * of twice the size (which interpolates the image onto a 2x finer grid), and padding an image to
 * a transform-friendly size with a smooth periodic continuation.
 */
public final class Spectra {
    private Spectra() {}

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
     * Places a w x h image at the top-left of a wp x hp grid and fills the margin with a smooth
     * blend from the right (bottom) edge back to the left (top) edge, so the periodic image the FFT
     * sees has no jump at its borders (a jump would spread a bright cross over the spectrum).
     */
    public static float[] padSmooth(float[] img, int w, int h, int wp, int hp) {
        float[] out = new float[wp * hp];
        int mx = wp - w, my = hp - h;
        for (int y = 0; y < h; y++) {
            System.arraycopy(img, y * w, out, y * wp, w);
            if (mx > 0) {
                float a = img[y * w + w - 1], b = img[y * w];
                for (int i = 0; i < mx; i++) {
                    double t = (i + 1.0) / (mx + 1.0);
                    double s = 0.5 - 0.5 * Math.cos(Math.PI * t);
                    out[y * wp + w + i] = (float) ((1 - s) * a + s * b);
                }
            }
        }
        if (my > 0) {
            for (int x = 0; x < wp; x++) {
                float a = out[(h - 1) * wp + x], b = out[x];
                for (int i = 0; i < my; i++) {
                    double t = (i + 1.0) / (my + 1.0);
                    double s = 0.5 - 0.5 * Math.cos(Math.PI * t);
                    out[(h + i) * wp + x] = (float) ((1 - s) * a + s * b);
                }
            }
        }
        return out;
    }

    /**
     * Transform size for a field of n pixels: room for a smooth margin of about 4 %, at least 16 px,
     * rounded up to a size JTransforms handles fast (2^a 3^b 5^c; e.g. 512 -> 540, whose 2x grid
     * 1080 transforms faster per pixel than 576's 1152).
     */
    public static int paddedSize(int n) {
        return Fft2D.smoothSize(n + Math.max(16, (int) Math.round(0.04 * n)));
    }
}
