package org.lagsim.recon;

import org.lagsim.estimate.AngleParameters;
import org.lagsim.estimate.IlluminationParameters;
import org.lagsim.fourier.Fft2D;
import org.lagsim.optics.Optics;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;

/** Minimal raw SIM generator on a 2x grid, for unit tests of the plan independent of the full simulator. */
final class QuickFixture {
    final int w, h;
    final float[] object2x;
    final float[][] planes;
    final IlluminationParameters params;

    QuickFixture(int w, int h, Optics optics, double kFraction, double m, long seed, double photons) {
        this.w = w;
        this.h = h;
        Random rnd = new Random(seed);
        int W = 2 * w, H = 2 * h;
        object2x = new float[W * H];
        for (int i = 0; i < w * h / 40; i++) object2x[rnd.nextInt(H) * W + rnd.nextInt(W)] += 1;
        double k = kFraction * optics.cutoffCyclesPerPx();
        List<AngleParameters> angles = new ArrayList<>();
        planes = new float[9][];
        Fft2D fft = Fft2D.of(W, H);
        for (int a = 0; a < 3; a++) {
            double th = Math.toRadians(10 + 60 * a);
            double kx = k * Math.cos(th), ky = k * Math.sin(th);
            double p0 = rnd.nextDouble() * 2 * Math.PI;
            double[] ph = AngleParameters.equidistantPhases(p0, 3);
            angles.add(new AngleParameters(kx, ky, ph, m));
            for (int p = 0; p < 3; p++) {
                float[] c = new float[2 * W * H];
                for (int y = 0; y < H; y++)
                    for (int x = 0; x < W; x++) {
                        double X = x / 2.0, Y = y / 2.0;
                        c[2 * (y * W + x)] = (float) (object2x[y * W + x] * (1 + m * Math.cos(2 * Math.PI * (kx * X + ky * Y) + ph[p])));
                    }
                fft.forward(c);
                for (int v = 0; v < H; v++)
                    for (int u = 0; u < W; u++) {
                        double fx = Fft2D.signedIndex(u, W) / (double) w, fy = Fft2D.signedIndex(v, H) / (double) h;
                        double o = optics.otf(fx, fy);
                        c[2 * (v * W + u)] *= o;
                        c[2 * (v * W + u) + 1] *= o;
                    }
                fft.inverse(c);
                float[] r = new float[w * h];
                double max = 0;
                for (int y = 0; y < h; y++)
                    for (int x = 0; x < w; x++) r[y * w + x] = c[2 * ((2 * y) * W + 2 * x)];
                planes[3 * a + p] = r;
            }
        }
        double max = 0;
        for (float[] r : planes) for (float v : r) max = Math.max(max, v);
        for (float[] r : planes)
            for (int i = 0; i < r.length; i++) {
                double lam = Math.max(0, r[i] / max * photons);
                r[i] = (float) (photons > 0 ? lam + Math.sqrt(lam) * rnd.nextGaussian() : r[i] / max * 1000);
            }
        params = new IlluminationParameters(angles);
    }

    SimFrame frame() { return SimFrame.of(w, h, planes); }
}
