package org.lagsim.batch;

import org.junit.jupiter.api.Test;
import org.lagsim.estimate.EstimationSettings;
import org.lagsim.estimate.IlluminationEstimator;
import org.lagsim.estimate.OutOfFocusLight;
import org.lagsim.model.IlluminationParameters;
import org.lagsim.model.SimFrame;
import org.lagsim.recon.Background;
import org.lagsim.recon.FilterScheme;
import org.lagsim.recon.FilterSettings;
import org.lagsim.recon.ReconstructionPlan;
import org.lagsim.simulate.Metrics;
import org.lagsim.simulate.SimulatedStack;
import org.lagsim.simulate.SimulationSettings;
import org.lagsim.simulate.Simulator;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertSame;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The automatic optical-sectioning decision, run as the command line runs it with its defaults: the
 * camera offset estimated from the data, the pattern estimated, the out-of-focus light measured, auto
 * decides, and the frame is reconstructed.
 */
class SectioningTest {
    private static final int SIZE = 128, N2 = 2 * SIZE, BORDER = 12;

    static final class Run {
        final Sectioning.Decision decision;
        final float[] image, wienerOut;

        Run(Sectioning.Decision decision, float[] image, float[] wienerOut) {
            this.decision = decision;
            this.image = image;
            this.wienerOut = wienerOut;
        }
    }

    static Run withDefaults(SimulatedStack s) {
        SimFrame f = s.frame(0);
        double bg = Background.estimate(f);
        IlluminationParameters p = IlluminationEstimator.estimate(f, s.optics(), bg, EstimationSettings.DEFAULT);
        Sectioning.Decision d = Sectioning.AUTO.decide(FilterSettings.DEFAULT, OutOfFocusLight.measure(f, s.optics(), bg, p));
        float[] img = ReconstructionPlan.create(SIZE, SIZE, s.optics(), p, d.filters).reconstruct(f, bg);
        float[] wiener = ReconstructionPlan.create(SIZE, SIZE, s.optics(), p, FilterSettings.DEFAULT).reconstruct(f, bg);
        return new Run(d, img, wiener);
    }

    /** The in-focus object with every frequency beyond the SIM support removed. */
    static float[] bandLimitedTruth(SimulatedStack s) {
        double support = s.optics().cutoffCyclesPerPx() + s.parameters().angle(0).kMagnitude();
        return Metrics.bandLimit(s.truth(0), N2, N2, 2, f -> f < support ? 1 : 0);
    }

    /** Pearson correlation of the two images after a Gaussian low-pass at 0.25 of the cutoff (the haze's frequencies), inside the border. */
    static double lowFrequencyCorrelation(float[] img, float[] truth, SimulatedStack s) {
        double f0 = 0.25 * s.optics().cutoffCyclesPerPx();
        float[] a = Metrics.bandLimit(img, N2, N2, 2, f -> Math.exp(-(f / f0) * (f / f0)));
        float[] b = Metrics.bandLimit(truth, N2, N2, 2, f -> Math.exp(-(f / f0) * (f / f0)));
        double sa = 0, sb = 0, n = 0;
        for (int y = BORDER; y < N2 - BORDER; y++)
            for (int x = BORDER; x < N2 - BORDER; x++) { sa += a[y * N2 + x]; sb += b[y * N2 + x]; n++; }
        double ma = sa / n, mb = sb / n, ab = 0, aa = 0, bb = 0;
        for (int y = BORDER; y < N2 - BORDER; y++)
            for (int x = BORDER; x < N2 - BORDER; x++) {
                double u = a[y * N2 + x] - ma, v = b[y * N2 + x] - mb;
                ab += u * v;
                aa += u * u;
                bb += v * v;
            }
        return ab / Math.sqrt(aa * bb);
    }

    @Test
    void thickSamplesGetSectioningThatKeepsTheInFocusPlane() {
        double worstCorrelation = 1, worstRatio = 0;
        for (double z : new double[] {2, 5}) {
            for (double strength : new double[] {1, 3}) {
                for (long seed : new long[] {31, 32}) {
                    SimulatedStack s = Simulator.simulate(SimulationSettings.preset("water60x").size(SIZE).seed(seed).peakPhotons(2000)
                            .defocusedLayer(strength, z).build());
                    Run r = withDefaults(s);
                    float[] truth = bandLimitedTruth(s);
                    double corr = lowFrequencyCorrelation(r.image, truth, s), corrWiener = lowFrequencyCorrelation(r.wienerOut, truth, s);
                    double err = Metrics.nrmsAfterAffineFit(r.image, truth, N2, N2, BORDER);
                    double errWiener = Metrics.nrmsAfterAffineFit(r.wienerOut, truth, N2, N2, BORDER);
                    System.out.printf("layer %.0fx at %.0f um, seed %d: %s; low-frequency correlation %.3f (Wiener out %.3f), in-focus error %.3f (Wiener out %.3f, ratio %.2f)%n",
                            strength, z, seed, r.decision.message, corr, corrWiener, err, errWiener, err / errWiener);
                    assertTrue(r.decision.on, r.decision.message);
                    assertEquals(FilterScheme.RL_WIENER, r.decision.filters.scheme());
                    assertTrue(r.decision.filters.attenuation());
                    worstCorrelation = Math.min(worstCorrelation, corr);
                    worstRatio = Math.max(worstRatio, err / errWiener);
                }
            }
        }
        System.out.printf("worst low-frequency correlation %.3f, worst error ratio to Wiener out %.3f%n", worstCorrelation, worstRatio);
        assertTrue(worstCorrelation >= 0.8, "low-frequency correlation with the in-focus truth " + worstCorrelation);
        assertTrue(worstRatio <= 0.9, "in-focus error at least 10 % below Wiener out's: ratio " + worstRatio);
    }

    @Test
    void thinAndTirfSamplesAreLeftAlone() {
        for (String preset : new String[] {"water60x", "tirf100x"}) {
            for (long seed : new long[] {41, 42}) {
                SimulatedStack s = Simulator.simulate(SimulationSettings.preset(preset).size(SIZE).seed(seed)
                        .sample(seed == 41 ? SimulationSettings.Sample.MIXED : SimulationSettings.Sample.FILAMENTS).build());
                Run r = withDefaults(s);
                System.out.printf("%s seed %d: %s%n", preset, seed, r.decision.message);
                assertFalse(r.decision.on, r.decision.message);
                assertSame(FilterSettings.DEFAULT, r.decision.filters, "off keeps the settings themselves");
                assertArrayEquals(r.wienerOut, r.image, "the result is today's");
            }
        }
    }

    @Test
    void onAndOffAreTheUsersChoice() {
        FilterSettings base = FilterSettings.DEFAULT.toBuilder().wienerParameter(0.1).attStrength(0.99).attFwhm(1.5).build();
        Sectioning.Decision on = Sectioning.ON.decide(base, null);
        assertTrue(on.on);
        assertEquals(FilterScheme.RL_WIENER, on.filters.scheme());
        assertEquals(0.1, on.filters.wienerParameter());
        assertTrue(on.message.contains("attenuation 0.99 / 1.5 1/um"), on.message);
        assertSame(base, Sectioning.OFF.decide(base, null).filters);
        assertFalse(Sectioning.AUTO.decide(base, null).on, "not measured: off");
        assertThrows(IllegalArgumentException.class, () -> Sectioning.parse("maybe"));
    }
}
