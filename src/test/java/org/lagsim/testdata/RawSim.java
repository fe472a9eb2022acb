package org.lagsim.testdata;

import org.lagsim.fourier.Fft2D;
import org.lagsim.layout.RawOrder;

import java.util.Random;

/**
 * Small raw SIM frames for layout and plugin tests: random beads times a cosine pattern
 * (3 angles 60 degrees apart, 3 equidistant phases), blurred by a Gaussian PSF, Poisson noise on a
 * camera offset. Not a faithful microscope (the core's Simulator is); enough to hold a clear
 * pattern at a chosen frequency.
 */
public final class RawSim {
    public int size = 128;
    public double k = 0.288;
    public double angle0 = 0.3;
    public double modulation = 0.8;
    public double psfSigmaPx = 1.14;
    public double peakPhotons = 1000;
    public double offset = 100;
    public int beads = 150;
    /** Multiplies the object's brightness, e.g. to make a blurred (dimmer) slice. */
    public double brightness = 1;
    /** Extra Gaussian blur of the object, to make a slice out of focus. */
    public double defocusSigmaPx = 0;
    public long seed = 1;

    /** The 9 planes in the given raw order. */
    public float[][] frame(RawOrder order) {
        Random rnd = new Random(seed);
        int n = size;
        float[] obj = new float[n * n];
        for (int b = 0; b < beads; b++) obj[rnd.nextInt(n) * n + rnd.nextInt(n)] += (float) (0.5 + rnd.nextDouble());
        float[] kernel = gaussianOtf(n, Math.hypot(psfSigmaPx, defocusSigmaPx));
        float[][] planes = new float[9][];
        float max = 0;
        float[][] clean = new float[9][];
        for (int a = 0; a < 3; a++) {
            double th = angle0 + a * Math.PI / 3, kx = k * Math.cos(th), ky = k * Math.sin(th);
            for (int p = 0; p < 3; p++) {
                double ph = 2 * Math.PI * p / 3;
                float[] em = new float[n * n];
                for (int y = 0; y < n; y++)
                    for (int x = 0; x < n; x++)
                        em[y * n + x] = (float) (obj[y * n + x] * (1 + modulation * Math.cos(2 * Math.PI * (kx * x + ky * y) + ph)));
                float[] img = convolve(em, kernel, n);
                clean[a * 3 + p] = img;
                for (float v : img) max = Math.max(max, v);
            }
        }
        double scale = peakPhotons * brightness / max;
        for (int i = 0; i < 9; i++) {
            float[] out = new float[n * n];
            for (int j = 0; j < out.length; j++) out[j] = (float) (offset + poisson(rnd, Math.max(0, clean[i][j] * scale) + 2));
            int a = i / 3, p = i % 3;
            planes[order.planeIndex(a, p, 3, 3)] = out;
        }
        return planes;
    }

    private static float[] gaussianOtf(int n, double sigma) {
        float[] otf = new float[n * n];
        for (int y = 0; y < n; y++)
            for (int x = 0; x < n; x++) {
                double fx = Fft2D.signedIndex(x, n) / (double) n, fy = Fft2D.signedIndex(y, n) / (double) n;
                otf[y * n + x] = (float) Math.exp(-2 * Math.PI * Math.PI * sigma * sigma * (fx * fx + fy * fy));
            }
        return otf;
    }

    private static float[] convolve(float[] img, float[] otf, int n) {
        float[] c = Fft2D.toComplex(img);
        Fft2D f = Fft2D.of(n, n);
        f.forward(c);
        for (int i = 0; i < otf.length; i++) {
            c[2 * i] *= otf[i];
            c[2 * i + 1] *= otf[i];
        }
        f.inverse(c);
        float[] out = new float[n * n];
        for (int i = 0; i < out.length; i++) out[i] = c[2 * i];
        return out;
    }

    private static double poisson(Random r, double mean) {
        if (mean > 30) return Math.max(0, Math.round(mean + Math.sqrt(mean) * r.nextGaussian()));
        double l = Math.exp(-mean), p = 1;
        int k = 0;
        do {
            k++;
            p *= r.nextDouble();
        } while (p > l);
        return k - 1;
    }
}
