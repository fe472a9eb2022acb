package org.lagsim.recon;

import org.lagsim.fourier.Fft2D;
import org.lagsim.simulate.SimulatedStack;
import org.lagsim.simulate.SimulationSettings;
import org.lagsim.simulate.Simulator;

/** Temporary: where (radially) the noise-free error of attenuation lies, and the transfer ratio there. */
public final class RadialStudy {
    public static void main(String[] args) {
        int n = 256;
        SimulatedStack ideal = Simulator.simulate(SimulationSettings.preset("water60x").size(128).peakPhotons(1e6).readNoise(0).seed(1).build());
        double fc = ideal.optics().cutoffCyclesPerPx();
        for (FilterScheme sc : new FilterScheme[] {FilterScheme.WIENER, FilterScheme.RL_WIENER}) {
            FilterSettings off = FilterSettings.builder().scheme(sc).build(), on = off.toBuilder().attenuation(true).build();
            float[] a = spec(AttenuationStudy.recon(ideal, off), n), b = spec(AttenuationStudy.recon(ideal, on), n);
            double[] err = new double[20], pow = new double[20], cross = new double[20];
            for (int v = 0; v < n; v++)
                for (int u = 0; u < n; u++) {
                    double f = Math.hypot(Fft2D.signedIndex(u, n), Fft2D.signedIndex(v, n)) / n * 2 / fc; // in cutoffs
                    int bin = (int) (f / 0.1);
                    if (bin >= 20) continue;
                    int i = 2 * (v * n + u);
                    double dr = b[i] - a[i], di = b[i + 1] - a[i + 1];
                    err[bin] += dr * dr + di * di;
                    pow[bin] += a[i] * a[i] + a[i + 1] * a[i + 1];
                    cross[bin] += a[i] * b[i] + a[i + 1] * b[i + 1];
                }
            StringBuilder s = new StringBuilder(sc.label() + "\n");
            for (int i = 0; i < 20; i++) s.append(String.format("  |f| %.1f-%.1f cutoff: rel err %.3f, transfer on/off %.3f, share of error %.3f%n",
                    0.1 * i, 0.1 * i + 0.1, Math.sqrt(err[i] / pow[i]), cross[i] / pow[i], err[i] / sum(err)));
            System.out.print(s);
        }
    }

    static double sum(double[] a) { double s = 0; for (double v : a) s += v; return s; }

    static float[] spec(float[] img, int n) {
        float[] c = Fft2D.toComplex(img);
        Fft2D.of(n, n).forward(c);
        c[0] = 0; c[1] = 0;
        return c;
    }
}
