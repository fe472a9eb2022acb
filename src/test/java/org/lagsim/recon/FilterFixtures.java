package org.lagsim.recon;

import org.lagsim.fourier.Fft2D;
import org.lagsim.optics.Optics;

import java.util.Random;

/** Small synthetic images and measures for the RL, sectioning and filter-scheme tests. */
final class FilterFixtures {
    private FilterFixtures() {}

    /** The detection OTF of the optics on a width x height FFT grid, in FFT order. */
    static float[] otfGrid(Optics optics, int width, int height) {
        float[] otf = new float[width * height];
        for (int v = 0; v < height; v++)
            for (int u = 0; u < width; u++)
                otf[v * width + u] = (float) optics.otf(Fft2D.signedIndex(u, width) / (double) width,
                        Fft2D.signedIndex(v, height) / (double) height);
        return otf;
    }

    /** Sparse beads: count isolated single-pixel sources of random brightness on a dark field. */
    static float[] beads(int width, int height, int count, long seed) {
        Random r = new Random(seed);
        float[] img = new float[width * height];
        for (int i = 0; i < count; i++) {
            int x = 4 + r.nextInt(width - 8), y = 4 + r.nextInt(height - 8);
            img[y * width + x] += 500 + 1000 * r.nextFloat();
        }
        return img;
    }

    /** Circular convolution with a real OTF, in double precision through a full complex FFT. */
    static float[] convolve(float[] img, float[] otf, int width, int height) {
        float[] c = Fft2D.toComplex(img);
        Fft2D fft = Fft2D.of(width, height);
        fft.forward(c);
        for (int i = 0; i < otf.length; i++) {
            c[2 * i] *= otf[i];
            c[2 * i + 1] *= otf[i];
        }
        fft.inverse(c);
        float[] out = new float[img.length];
        for (int i = 0; i < out.length; i++) out[i] = c[2 * i];
        return out;
    }

    /** Poisson counts with the given means: Knuth's method for small means, normal approximation above 50. */
    static float[] poisson(float[] mean, long seed) {
        Random r = new Random(seed);
        float[] out = new float[mean.length];
        for (int i = 0; i < mean.length; i++) {
            double m = mean[i];
            if (m > 50) {
                out[i] = (float) Math.max(0, Math.round(m + Math.sqrt(m) * r.nextGaussian()));
            } else {
                double limit = Math.exp(-m), p = 1;
                int k = -1;
                do { k++; p *= r.nextDouble(); } while (p > limit);
                out[i] = k;
            }
        }
        return out;
    }

    static double rms(float[] a, float[] b) {
        double s = 0;
        for (int i = 0; i < a.length; i++) {
            double d = a[i] - b[i];
            s += d * d;
        }
        return Math.sqrt(s / a.length);
    }

    static double sum(float[] a) {
        double s = 0;
        for (float v : a) s += v;
        return s;
    }

    static float min(float[] a) {
        float m = Float.POSITIVE_INFINITY;
        for (float v : a) m = Math.min(m, v);
        return m;
    }

    /** Least-squares scale a minimising |a out - truth| over the field without a border margin. */
    static double fitScale(float[] out, float[] truth, int n, int margin) {
        double ot = 0, oo = 0;
        for (int i = margin; i < n - margin; i++)
            for (int j = margin; j < n - margin; j++) {
                double o = out[i * n + j];
                ot += o * truth[i * n + j];
                oo += o * o;
            }
        return ot / oo;
    }

    /** Energy of an n x n image's spectrum inside discs of the given radius (bins) around the given bins and their mirrors. */
    static double spectralEnergyNear(float[] img, int n, double[][] centresBins, double radiusBins) {
        float[] c = Fft2D.toComplex(img);
        Fft2D.of(n, n).forward(c);
        double e = 0;
        for (int v = 0; v < n; v++)
            for (int u = 0; u < n; u++) {
                double fu = Fft2D.signedIndex(u, n), fv = Fft2D.signedIndex(v, n);
                for (double[] ctr : centresBins) {
                    if (Math.hypot(fu - ctr[0], fv - ctr[1]) <= radiusBins || Math.hypot(fu + ctr[0], fv + ctr[1]) <= radiusBins) {
                        int i = 2 * (v * n + u);
                        e += (double) c[i] * c[i] + (double) c[i + 1] * c[i + 1];
                        break;
                    }
                }
            }
        return e;
    }
}
