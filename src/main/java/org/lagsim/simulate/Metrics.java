package org.lagsim.simulate;

import org.lagsim.fourier.Fft2D;

/**
 * Image-quality measures for comparing reconstructions with a simulated truth: error after the
 * best affine fit, band-limiting a truth by any radial transfer function, Fourier upsampling of a
 * widefield image to the 2x grid, resolution from a Fourier wedge correlation against the truth,
 * and spectral energy near given frequencies (the "honeycomb" of wrong parameters). Frequencies are
 * in cycles per raw pixel; {@code samplesPerRawPx} says on which grid an image lives (1 raw, 2 output).
 */
public final class Metrics {
    private Metrics() {}

    /** A transfer function of the radial spatial frequency, in cycles per raw pixel. */
    @FunctionalInterface
    public interface RadialFilter {
        double at(double cyclesPerRawPx);
    }

    /**
     * Normalised RMS error of image against reference after the least-squares fit a image + b,
     * so units and offsets do not matter: RMS(a img + b - ref) / standard deviation of ref.
     * 0 is a perfect match, 1 is no better than a constant.
     */
    public static double nrmsAfterAffineFit(float[] img, float[] ref) {
        if (img.length != ref.length) throw new IllegalArgumentException("image has " + img.length + " pixels, reference " + ref.length);
        return nrms(img, ref, null);
    }

    /** As {@link #nrmsAfterAffineFit(float[], float[])}, ignoring a border of the given width (edge artefacts). */
    public static double nrmsAfterAffineFit(float[] img, float[] ref, int width, int height, int border) {
        if (img.length != width * height || ref.length != width * height)
            throw new IllegalArgumentException("images must both be " + width + "x" + height);
        if (2 * border >= Math.min(width, height)) throw new IllegalArgumentException("border " + border + " leaves no pixels");
        boolean[] use = new boolean[width * height];
        for (int y = border; y < height - border; y++)
            for (int x = border; x < width - border; x++) use[y * width + x] = true;
        return nrms(img, ref, use);
    }

    private static double nrms(float[] img, float[] ref, boolean[] use) {
        double n = 0, sx = 0, sy = 0;
        for (int i = 0; i < img.length; i++) {
            if (use != null && !use[i]) continue;
            n++;
            sx += img[i];
            sy += ref[i];
        }
        double mx = sx / n, my = sy / n, sxx = 0, sxy = 0, syy = 0;
        for (int i = 0; i < img.length; i++) {
            if (use != null && !use[i]) continue;
            double dx = img[i] - mx, dy = ref[i] - my;
            sxx += dx * dx;
            sxy += dx * dy;
            syy += dy * dy;
        }
        if (syy <= 0) throw new IllegalArgumentException("the reference is constant: an error relative to it is undefined");
        double a = sxx > 0 ? sxy / sxx : 0;
        // Residual of the optimal fit, in closed form: syy - a sxy.
        double res = Math.max(0, syy - a * sxy);
        return Math.sqrt(res / syy);
    }

    /** A real transfer function of the 2D spatial frequency (fx along columns, fy along rows), in cycles per raw pixel. */
    @FunctionalInterface
    public interface SpectralFilter {
        double at(double fx, double fy);
    }

    /** The image filtered by a radial transfer function (applied to its spectrum, zero phase). */
    public static float[] bandLimit(float[] img, int width, int height, int samplesPerRawPx, RadialFilter filter) {
        return bandLimit(img, width, height, samplesPerRawPx, (SpectralFilter) (fx, fy) -> filter.at(Math.hypot(fx, fy)));
    }

    /** The image filtered by a 2D transfer function, for filters that are not radial (a camera pixel's sinc). */
    public static float[] bandLimit(float[] img, int width, int height, int samplesPerRawPx, SpectralFilter filter) {
        checkSize(img, width, height);
        float[] c = Fft2D.toComplex(img);
        Fft2D fft = Fft2D.of(width, height);
        fft.forward(c);
        for (int v = 0; v < height; v++) {
            double fy = Fft2D.signedIndex(v, height) / (double) height;
            for (int u = 0; u < width; u++) {
                double fx = Fft2D.signedIndex(u, width) / (double) width;
                float g = (float) filter.at(fx * samplesPerRawPx, fy * samplesPerRawPx);
                int q = 2 * (v * width + u);
                c[q] *= g;
                c[q + 1] *= g;
            }
        }
        fft.inverse(c);
        return real(c);
    }

    /**
     * Fourier (zero-padding) interpolation of a raw-grid image to the 2x grid, pixel (i, j) of the
     * result centred at raw coordinate (j/2, i/2); values keep their scale. The Nyquist bins of even
     * sizes are split between +N/2 and -N/2 so the result stays real and symmetric.
     */
    public static float[] upsample2x(float[] raw, int width, int height) {
        checkSize(raw, width, height);
        float[] c = Fft2D.toComplex(raw);
        Fft2D.of(width, height).forward(c);
        int w2 = 2 * width, h2 = 2 * height;
        float[] big = new float[2 * w2 * h2];
        for (int v = 0; v < height; v++) {
            int sv = Fft2D.signedIndex(v, height);
            boolean nyqV = height % 2 == 0 && sv == -height / 2;
            for (int u = 0; u < width; u++) {
                int su = Fft2D.signedIndex(u, width);
                boolean nyqU = width % 2 == 0 && su == -width / 2;
                float re = c[2 * (v * width + u)], im = c[2 * (v * width + u) + 1];
                for (int a = 0; a < (nyqV ? 2 : 1); a++) {
                    int tv = Fft2D.binOf(a == 0 ? sv : -sv, h2);
                    for (int b = 0; b < (nyqU ? 2 : 1); b++) {
                        int tu = Fft2D.binOf(b == 0 ? su : -su, w2);
                        float f = (nyqV ? 0.5f : 1f) * (nyqU ? 0.5f : 1f) * 4f;
                        big[2 * (tv * w2 + tu)] += f * re;
                        big[2 * (tv * w2 + tu) + 1] += f * im;
                    }
                }
            }
        }
        Fft2D.of(w2, h2).inverse(big);
        return real(big);
    }

    /**
     * Resolution along each direction: the Fourier correlation of image and truth is computed in
     * wedges of +-halfWidthDeg around each direction (and its opposite), in rings one frequency bin
     * wide pooled over +-2 bins; the result is the highest frequency (cycles per raw pixel) up to
     * which the correlation stays at or above the threshold. Both images are tapered at their edges
     * first, so the field's borders do not leak into every ring.
     */
    public static double[] resolution(float[] img, float[] truth, int width, int height, int samplesPerRawPx,
                                      double[] directionsRad, double halfWidthDeg, double threshold) {
        checkSize(img, width, height);
        checkSize(truth, width, height);
        float[] a = tapered(img, width, height), b = tapered(truth, width, height);
        Fft2D fft = Fft2D.of(width, height);
        fft.forward(a);
        fft.forward(b);
        int n = Math.min(width, height);
        int bins = n / 2;
        double df = 1.0 / n;
        double half = Math.toRadians(halfWidthDeg);
        double[] out = new double[directionsRad.length];
        for (int d = 0; d < directionsRad.length; d++) {
            double[] cross = new double[bins + 1], pa = new double[bins + 1], pb = new double[bins + 1];
            for (int v = 0; v < height; v++) {
                double fy = Fft2D.signedIndex(v, height) / (double) height;
                for (int u = 0; u < width; u++) {
                    double fx = Fft2D.signedIndex(u, width) / (double) width;
                    int bin = (int) Math.round(Math.hypot(fx, fy) / df);
                    if (bin > bins || bin == 0) continue;
                    if (axialDistance(Math.atan2(fy, fx), directionsRad[d]) > half) continue;
                    int q = 2 * (v * width + u);
                    cross[bin] += a[q] * b[q] + a[q + 1] * b[q + 1];
                    pa[bin] += a[q] * a[q] + a[q + 1] * a[q + 1];
                    pb[bin] += b[q] * b[q] + b[q + 1] * b[q + 1];
                }
            }
            int last = 0;
            for (int bin = 3; bin <= bins - 2; bin++) {
                double c = 0, sa = 0, sb = 0;
                for (int k = bin - 2; k <= bin + 2; k++) {
                    c += cross[k];
                    sa += pa[k];
                    sb += pb[k];
                }
                double corr = sa > 0 && sb > 0 ? c / Math.sqrt(sa * sb) : 0;
                if (corr < threshold) break;
                last = bin;
            }
            out[d] = last * df * samplesPerRawPx;
        }
        return out;
    }

    /** Angle between two directions taken as axes (theta and theta + pi are the same axis), in 0..pi/2. */
    private static double axialDistance(double a, double b) {
        double d = Math.abs(a - b) % Math.PI;
        return Math.min(d, Math.PI - d);
    }

    /**
     * Fraction of the image's spectral energy (without the mean) lying within radius of the given
     * frequencies or their negatives (each {kx, ky} in cycles per raw pixel).
     */
    public static double spectralEnergyNear(float[] img, int width, int height, int samplesPerRawPx, double[][] positions, double radius) {
        checkSize(img, width, height);
        float[] c = Fft2D.toComplex(img);
        double mean = 0;
        for (float v : img) mean += v;
        mean /= img.length;
        for (int i = 0; i < img.length; i++) c[2 * i] -= (float) mean;
        Fft2D.of(width, height).forward(c);
        double total = 0, near = 0;
        for (int v = 0; v < height; v++) {
            double fy = Fft2D.signedIndex(v, height) / (double) height * samplesPerRawPx;
            for (int u = 0; u < width; u++) {
                double fx = Fft2D.signedIndex(u, width) / (double) width * samplesPerRawPx;
                int q = 2 * (v * width + u);
                double e = c[q] * c[q] + c[q + 1] * c[q + 1];
                total += e;
                for (double[] k : positions) {
                    if (Math.hypot(fx - k[0], fy - k[1]) <= radius || Math.hypot(fx + k[0], fy + k[1]) <= radius) {
                        near += e;
                        break;
                    }
                }
            }
        }
        return total > 0 ? near / total : 0;
    }

    /** Mean-free copy with a cosine taper over the outer eighth of each side, as an interleaved complex array. */
    private static float[] tapered(float[] img, int width, int height) {
        double mean = 0;
        for (float v : img) mean += v;
        mean /= img.length;
        double[] wx = taper(width), wy = taper(height);
        float[] c = new float[2 * img.length];
        for (int y = 0; y < height; y++)
            for (int x = 0; x < width; x++) c[2 * (y * width + x)] = (float) ((img[y * width + x] - mean) * wx[x] * wy[y]);
        return c;
    }

    private static double[] taper(int n) {
        double[] t = new double[n];
        int ramp = Math.max(1, n / 8);
        for (int i = 0; i < n; i++) {
            int d = Math.min(i, n - 1 - i);
            t[i] = d >= ramp ? 1 : 0.5 - 0.5 * Math.cos(Math.PI * (d + 0.5) / ramp);
        }
        return t;
    }

    private static float[] real(float[] c) {
        float[] r = new float[c.length / 2];
        for (int i = 0; i < r.length; i++) r[i] = c[2 * i];
        return r;
    }

    private static void checkSize(float[] img, int width, int height) {
        if (img.length != width * height)
            throw new IllegalArgumentException("image has " + img.length + " pixels, not " + width + "x" + height);
    }
}
