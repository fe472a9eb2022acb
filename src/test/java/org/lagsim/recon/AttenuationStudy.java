package org.lagsim.recon;

import org.lagsim.simulate.Metrics;
import org.lagsim.simulate.SimulatedStack;
import org.lagsim.simulate.SimulationSettings;
import org.lagsim.simulate.Simulator;

import java.util.Locale;

/** Temporary study harness: in-focus error and haze kept for attenuation variants. */
public final class AttenuationStudy {
    static final int SIZE = 128, N2 = 2 * SIZE, BORDER = 12;

    public static void main(String[] args) {
        double[][] layers = {{1, 1}, {3, 1}, {1, 2}, {3, 2}, {1, 5}, {3, 5}};
        double[] photons = {300, 3000};
        String[] variants = args.length > 0 ? args : new String[] {"v0", "flat", "fw0.8", "fw1.6", "p2", "z0.7", "s0.7"};
        for (double ph : photons) {
            double[][][] acc = new double[2][variants.length][6];
            for (long seed = 1; seed <= 3; seed++) {
                SimulationSettings.Builder b = SimulationSettings.preset("water60x").size(SIZE).sample(SimulationSettings.Sample.MIXED).peakPhotons(ph).seed(seed);
                SimulatedStack thin = Simulator.simulate(b.build());
                SimulatedStack ideal = Simulator.simulate(b.peakPhotons(1e6).readNoise(0).build());
                SimulatedStack[] thick = new SimulatedStack[layers.length];
                for (int l = 0; l < layers.length; l++)
                    thick[l] = Simulator.simulate(SimulationSettings.preset("water60x").size(SIZE).sample(SimulationSettings.Sample.MIXED).peakPhotons(ph).seed(seed).defocusedLayer(layers[l][0], layers[l][1]).build());
                FilterScheme[] schemes = {FilterScheme.WIENER, FilterScheme.RL_WIENER};
                for (int si = 0; si < 2; si++) {
                    FilterSettings off = FilterSettings.builder().scheme(schemes[si]).build();
                    FilterSettings on = off.toBuilder().attenuation(true).build();
                    float[] ref = recon(ideal, off);
                    double eOff = Metrics.nrmsAfterAffineFit(recon(thin, off), ref, N2, N2, BORDER);
                    for (int vi = 0; vi < variants.length; vi++) {
                        float[] thinOn = recon(thin, on);
                        double[] a = acc[si][vi];
                        a[0] += eOff / 3;
                        a[1] += Metrics.nrmsAfterAffineFit(thinOn, ref, N2, N2, BORDER) / 3;
                        a[4] += Metrics.nrmsAfterAffineFit(recon(ideal, on), ref, N2, N2, BORDER) / 3;
                        for (SimulatedStack t : thick) {
                            float[] thickOn = recon(t, on);
                            a[2] += Metrics.nrmsAfterAffineFit(thickOn, ref, N2, N2, BORDER) / (3 * layers.length);
                            a[3] += haze(thickOn, thinOn, thin, t) / (3 * layers.length);
                        }
                    }
                }
            }
            for (int si = 0; si < 2; si++)
                for (int vi = 0; vi < variants.length; vi++) {
                    double[] a = acc[si][vi];
                    System.out.printf(Locale.ROOT, "%-18s %5.0f ph %-14s thin: off %.3f on %.3f (noise-free %.3f) | thick on %.3f | haze kept %.3f%n",
                            si == 0 ? "Wiener out" : "RL in + Wiener out", ph, variants[vi], a[0], a[1], a[4], a[2], a[3]);
                }
        }
    }

    static void reset() {}
    static float[] recon(SimulatedStack s, FilterSettings fs) {
        return ReconstructionPlan.create(SIZE, SIZE, s.optics(), s.parameters(), fs).reconstruct(s.frame(0), s.cameraOffset());
    }

    /** Smoothed rms of the layer's share (thick - thin, in photons) relative to the true layer's. */
    static double haze(float[] thickRec, float[] thinRec, SimulatedStack thin, SimulatedStack thick) {
        double support = thin.optics().cutoffCyclesPerPx() + thin.parameters().angle(0).kMagnitude();
        float[] truth = Metrics.bandLimit(thin.truth(0), N2, N2, 2, f -> f < support ? 1 : 0);
        double a = FilterFixtures.fitScale(thinRec, truth, N2, BORDER);
        float[] diff = new float[thickRec.length];
        for (int i = 0; i < diff.length; i++) diff[i] = (float) (a * (thickRec[i] - thinRec[i]));
        double f0 = 0.25 * thin.optics().cutoffCyclesPerPx();
        float[] ds = Metrics.bandLimit(diff, N2, N2, 2, f -> Math.exp(-(f / f0) * (f / f0)));
        float[] ls = Metrics.bandLimit(thick.outOfFocus2x(), N2, N2, 2, f -> Math.exp(-(f / f0) * (f / f0)));
        double e2 = 0, e2t = 0;
        for (int y = BORDER; y < N2 - BORDER; y++)
            for (int x = BORDER; x < N2 - BORDER; x++) {
                int k = y * N2 + x;
                e2 += ds[k] * ds[k];
                e2t += ls[k] * ls[k];
            }
        return Math.sqrt(e2 / e2t);
    }
}
