package org.lagsim.recon;

import org.lagsim.simulate.Metrics;
import org.lagsim.simulate.SimulatedStack;
import org.lagsim.simulate.SimulationSettings;
import org.lagsim.simulate.Simulator;

import java.util.Locale;

/**
 * Prints the tables of docs/filters.md, "OTF attenuation": (1) per defocused layer, the in-focus
 * error and the out-of-focus light kept with and without attenuation; (2) the attenuation FWHM's
 * trade-off, averaged over the layers; (3) the attenuation overlap, the in-focus mean lost and the
 * out-of-focus light kept against the pattern frequency. The simulator's water60x preset (60X water
 * lens, pattern at 0.67 of the cutoff), 128 px, beads and filaments, seeds 1-3. The in-focus error
 * is the normalised RMS error after an affine fit against the same scheme's result, without
 * attenuation, of the layer-free scene at 10^6 photons: the in-focus object as the filter shows it.
 * Not a test; run from the repository root after mvn test-compile:
 * java -cp target/test-classes:target/classes:&lt;deps&gt; org.lagsim.recon.AttenuationTables
 */
public final class AttenuationTables {
    private static final int SIZE = 128, N2 = 2 * SIZE, B = AttenuationFixtures.BORDER;
    private static final FilterScheme[] SCHEMES = {FilterScheme.WIENER, FilterScheme.RL_WIENER};
    private static final double[][] LAYERS = {{1, 1}, {3, 1}, {1, 2}, {3, 2}, {1, 5}, {3, 5}};
    private static final double[] FWHM = {0.8, 1.2, 1.6};
    private static final int SEEDS = 3;

    private AttenuationTables() {}

    public static void main(String[] args) {
        layersAndWidths();
        overlap();
    }

    private static SimulationSettings.Builder water(double photons, long seed) {
        return SimulationSettings.preset("water60x").size(SIZE).sample(SimulationSettings.Sample.MIXED).peakPhotons(photons).seed(seed);
    }

    private static float[] recon(SimulatedStack s, FilterSettings f) {
        return ReconstructionPlan.create(SIZE, SIZE, s.optics(), s.parameters(), f).reconstruct(s.frame(0), s.cameraOffset());
    }

    private static double error(float[] img, float[] ref) { return Metrics.nrmsAfterAffineFit(img, ref, N2, N2, B); }

    private static void layersAndWidths() {
        for (double photons : new double[] {300, 3000}) {
            // [scheme][fwhm index, or FWHM.length for no attenuation][layer][thin error, thick error, kept]
            double[][][][] acc = new double[SCHEMES.length][FWHM.length + 1][LAYERS.length][3];
            for (long seed = 1; seed <= SEEDS; seed++) {
                SimulatedStack thin = Simulator.simulate(water(photons, seed).build());
                SimulatedStack ideal = Simulator.simulate(water(1e6, seed).readNoise(0).build());
                SimulatedStack[] thick = new SimulatedStack[LAYERS.length];
                for (int l = 0; l < LAYERS.length; l++) thick[l] = Simulator.simulate(water(photons, seed).defocusedLayer(LAYERS[l][0], LAYERS[l][1]).build());
                for (int si = 0; si < SCHEMES.length; si++) {
                    FilterSettings off = FilterSettings.builder().scheme(SCHEMES[si]).build();
                    float[] ref = recon(ideal, off);
                    for (int fi = 0; fi <= FWHM.length; fi++) {
                        FilterSettings f = fi == FWHM.length ? off : off.toBuilder().attenuation(true).attFwhm(FWHM[fi]).build();
                        float[] thinRec = recon(thin, f);
                        double eThin = error(thinRec, ref);
                        for (int l = 0; l < LAYERS.length; l++) {
                            float[] t = recon(thick[l], f);
                            double[] a = acc[si][fi][l];
                            a[0] += eThin / SEEDS;
                            a[1] += error(t, ref) / SEEDS;
                            a[2] += AttenuationFixtures.layerKept(t, thinRec, thin, thick[l]) / SEEDS;
                        }
                    }
                }
            }
            System.out.printf(Locale.ROOT, "%n(1) peak %.0f photons, attenuation 0.995 / 1.2 1/um: per layer, in-focus error without -> with attenuation, out-of-focus light kept without -> with%n", photons);
            for (int si = 0; si < SCHEMES.length; si++)
                for (int l = 0; l < LAYERS.length; l++) {
                    double[] o = acc[si][FWHM.length][l], w = acc[si][1][l];
                    System.out.printf(Locale.ROOT, "| %s | %.0fx at %.0f um | %.3f -> %.3f | %.2f -> %.2f |%n",
                            SCHEMES[si].label(), LAYERS[l][0], LAYERS[l][1], o[1], w[1], o[2], w[2]);
                }
            System.out.printf(Locale.ROOT, "%n(2) peak %.0f photons: mean over the layers; thin sample's in-focus error, thick samples' in-focus error, out-of-focus light kept%n", photons);
            for (int si = 0; si < SCHEMES.length; si++)
                for (int fi = FWHM.length; fi >= 0; fi--) {
                    double[] m = new double[3];
                    for (int l = 0; l < LAYERS.length; l++) for (int k = 0; k < 3; k++) m[k] += acc[si][fi][l][k] / LAYERS.length;
                    System.out.printf(Locale.ROOT, "| %s | %s | %.3f | %.3f | %.2f |%n", SCHEMES[si].label(),
                            fi == FWHM.length ? "off" : String.format(Locale.ROOT, "%.1f /um", FWHM[fi]), m[0], m[1], m[2]);
                }
        }
    }

    private static void overlap() {
        System.out.printf(Locale.ROOT, "%n(3) peak 3000 photons, far-defocus layer 3x (blur 1.5 um): overlap, in-focus mean lost, light kept with / without attenuation%n");
        for (FilterScheme sc : SCHEMES)
            for (double kf : new double[] {0.5, 0.67, 0.75, 0.8, 0.85, 0.9, 0.95, 1.04}) {
                double[] acc = new double[3];
                for (long seed = 1; seed <= SEEDS; seed++) {
                    SimulationSettings.Builder b = SimulationSettings.preset("water60x").kFractionOfCutoff(kf).size(SIZE).peakPhotons(3000).seed(seed);
                    SimulatedStack thin = Simulator.simulate(b.build()), thick = Simulator.simulate(b.outOfFocus(3, 1500).build());
                    FilterSettings off = FilterSettings.builder().scheme(sc).build(), on = off.toBuilder().attenuation(true).build();
                    float[] tOff = recon(thin, off), tOn = recon(thin, on);
                    acc[0] += ReconstructionPlan.attenuationOverlap(thin.optics(), thin.parameters(), on) / SEEDS;
                    acc[1] += AttenuationFixtures.meanLoss(tOn, tOff, N2, B) / SEEDS;
                    acc[2] += AttenuationFixtures.layerKept(recon(thick, on), tOn, thin, thick)
                            / AttenuationFixtures.layerKept(recon(thick, off), tOff, thin, thick) / SEEDS;
                }
                System.out.printf(Locale.ROOT, "| %s | %.2f | %.3f | %.1f %% | %.2f |%n", sc.label(), kf, acc[0], 100 * acc[1], acc[2]);
            }
    }
}
