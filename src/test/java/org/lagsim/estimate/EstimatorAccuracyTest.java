package org.lagsim.estimate;

import org.lagsim.model.AngleParameters;
import org.lagsim.model.IlluminationParameters;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.lagsim.simulate.SimulatedStack;
import org.lagsim.simulate.SimulationSettings;
import org.lagsim.simulate.Simulator;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The estimator against the simulator's known patterns, over 20 seeds per preset at 128 and 256 px
 * (95th percentile and worst case of the k, phase and modulation errors), on one 512 px field per
 * preset (k within 0.05 raw Fourier bins, phases within 0.1 rad, modulation within 0.1), at low
 * light and with uneven phase steps.
 *
 * <p>Phases are compared at the field centre, where the estimator measures them: a k error dk
 * moves the phase reported for pixel (0, 0) by 2 pi dk . centre, which the k bound already covers;
 * the test also bounds that extrapolated phase at pixel (0, 0) by 0.1 rad plus that term.
 */
class EstimatorAccuracyTest {
    static final int SEEDS = 20;

    /** Bounds are about 1.5x the errors measured over these seeds (printed, and quoted in docs/reconstruction.md). */
    @ParameterizedTest(name = "{0} {1}px, 20 seeds")
    @CsvSource({
        "tirf100x, 128, 0.041, 0.056, 0.03, 0.058, 0.014", "tirf100x, 256, 0.011, 0.014, 0.008, 0.011, 0.0075",
        "water60x, 128, 0.007, 0.0085, 0.011, 0.0125, 0.0075", "water60x, 256, 0.003, 0.0035, 0.0036, 0.0062, 0.006",
        "nyquist, 128, 0.033, 0.036, 0.026, 0.043, 0.02", "nyquist, 256, 0.0083, 0.01, 0.008, 0.0114, 0.009"})
    void kAndPhaseErrorsOverManySeeds(String preset, int size, double p95Bins, double maxBins, double p95Phase, double maxPhase, double maxDm) {
        double[] dk = new double[3 * SEEDS], dph = new double[9 * SEEDS], dm = new double[3 * SEEDS];
        for (int seed = 0; seed < SEEDS; seed++) {
            SimulatedStack s = Simulator.simulate(SimulationSettings.preset(preset).size(size).peakPhotons(5000).seed(100 + seed).build());
            EstimationResult r = IlluminationEstimator.estimateDetailed(s.frame(0), s.optics(), s.cameraOffset(), EstimationSettings.DEFAULT);
            assertTrue(r.allFound(), "seed " + seed + ": " + r.noPatternMessage());
            double[][] e = errors(s, r.parameters());
            for (int a = 0; a < 3; a++) {
                dk[3 * seed + a] = e[a][0];
                dm[3 * seed + a] = e[a][1];
                for (int p = 0; p < 3; p++) dph[9 * seed + 3 * a + p] = e[a][2 + p];
            }
        }
        double k95 = percentile(dk, 0.95), ph95 = percentile(dph, 0.95);
        System.out.printf("%s %d px, %d seeds: k error p50 %.4f p95 %.4f max %.4f bins; phase p50 %.4f p95 %.4f max %.4f rad; modulation max %.3f%n",
                preset, size, SEEDS, percentile(dk, 0.5), k95, percentile(dk, 1), percentile(dph, 0.5), ph95, percentile(dph, 1), percentile(dm, 1));
        assertTrue(k95 < p95Bins, "95th percentile of the k error " + k95 + " bins");
        assertTrue(ph95 < p95Phase, "95th percentile of the phase error " + ph95 + " rad");
        assertTrue(percentile(dk, 1) < maxBins, "worst k error " + percentile(dk, 1) + " bins");
        assertTrue(percentile(dph, 1) < maxPhase, "worst phase error " + percentile(dph, 1) + " rad");
        assertTrue(percentile(dm, 1) < maxDm, "worst modulation error " + percentile(dm, 1));
    }

    @ParameterizedTest(name = "{0} 512px")
    @CsvSource({"tirf100x", "water60x", "nyquist"})
    void recoversKPhaseAndModulationOnALargeField(String preset) {
        SimulatedStack s = Simulator.simulate(SimulationSettings.preset(preset).size(512).peakPhotons(5000).seed(512 + preset.hashCode()).build());
        IlluminationParameters est = IlluminationEstimator.estimate(s.frame(0), s.optics(), s.cameraOffset(), EstimationSettings.DEFAULT);
        assertMatches(s, est, 512, 0.05, 0.1, 0.1);
    }

    static double percentile(double[] v, double p) {
        double[] s = v.clone();
        java.util.Arrays.sort(s);
        return s[Math.min(s.length - 1, (int) Math.floor(p * s.length))];
    }

    /** Per angle: k error (raw bins), modulation error, and the three phase errors at the field centre (rad). */
    static double[][] errors(SimulatedStack s, IlluminationParameters est) {
        IlluminationParameters truth = s.parameters();
        double cx = (s.width() - 1) / 2.0, cy = (s.height() - 1) / 2.0;
        double[][] out = new double[truth.nAngles()][];
        for (int a = 0; a < truth.nAngles(); a++) {
            AngleParameters t = truth.angle(a), e = est.angle(a);
            double sign = Math.signum(t.kx() * e.kx() + t.ky() * e.ky());
            double ekx = sign * e.kx(), eky = sign * e.ky();
            double[] r = new double[2 + t.nPhases()];
            r[0] = Math.hypot((ekx - t.kx()) * s.width(), (eky - t.ky()) * s.height());
            r[1] = Math.abs(e.modulation() - t.modulation());
            for (int p = 0; p < t.nPhases(); p++) {
                double atCentreEst = sign * e.phase(p) + 2 * Math.PI * (ekx * cx + eky * cy);
                double atCentreTrue = t.phase(p) + 2 * Math.PI * (t.kx() * cx + t.ky() * cy);
                r[2 + p] = Math.abs(EstimationMath.wrap(atCentreEst - atCentreTrue));
            }
            out[a] = r;
        }
        return out;
    }

    @ParameterizedTest(name = "{0} at 100 photons")
    @CsvSource({"tirf100x", "water60x", "nyquist"})
    void stillFindsThePatternAtOneHundredPhotons(String preset) {
        SimulatedStack s = Simulator.simulate(SimulationSettings.preset(preset).size(256).peakPhotons(100).seed(11).build());
        IlluminationParameters est = IlluminationEstimator.estimate(s.frame(0), s.optics(), s.cameraOffset(), EstimationSettings.DEFAULT);
        // Success at low light: every angle locked on the right peak, phases usable for reconstruction.
        assertMatches(s, est, 256, 0.15, 0.35, 0.25);
    }

    /**
     * At low light the template's own noise inflates the modulation fit's denominator: without its
     * subtraction the modulation reads low (mean -0.034 at 100 photons, TIRF 128 px). Over 15 seeds
     * the mean signed error must stay within 0.015 of zero (measured -0.005).
     */
    @org.junit.jupiter.api.Test
    void theModulationIsNotBiasedLowAtLowLight() {
        double sum = 0;
        int count = 0;
        for (int seed = 0; seed < 15; seed++) {
            SimulatedStack s = Simulator.simulate(SimulationSettings.preset("tirf100x").size(128).peakPhotons(100).seed(300 + seed).build());
            EstimationResult r = IlluminationEstimator.estimateDetailed(s.frame(0), s.optics(), s.cameraOffset(), EstimationSettings.DEFAULT);
            for (int a = 0; a < 3; a++) {
                if (!r.found(a)) continue;
                sum += r.parameters().angle(a).modulation() - s.parameters().angle(a).modulation();
                count++;
            }
        }
        double mean = sum / count;
        System.out.printf("TIRF 128 px, 100 photons, 15 seeds: %d angles found, mean modulation error %+.4f%n", count, mean);
        assertTrue(count >= 36, "only " + count + " of 45 angles found");
        assertTrue(Math.abs(mean) < 0.015, "mean modulation error " + mean);
    }

    @ParameterizedTest(name = "non-equidistant phases {0}")
    @CsvSource({"tirf100x", "water60x"})
    void fitsEachImagesOwnPhaseWhenStepsAreNotEquidistant(String preset) {
        SimulatedStack s = Simulator.simulate(SimulationSettings.preset(preset).size(256).peakPhotons(5000).phaseStepErrorRad(0.4).seed(5).build());
        IlluminationParameters est = IlluminationEstimator.estimate(s.frame(0), s.optics(), s.cameraOffset(), EstimationSettings.DEFAULT);
        // Steps off by up to 0.4 rad: each image's own phase is found.
        assertMatches(s, est, 256, 0.05, 0.1, 0.1);
    }

    static void assertMatches(SimulatedStack s, IlluminationParameters est, int size, double maxDkBins, double maxPhase, double maxDm) {
        IlluminationParameters truth = s.parameters();
        assertEquals(truth.nAngles(), est.nAngles());
        double cx = (s.width() - 1) / 2.0, cy = (s.height() - 1) / 2.0;
        for (int a = 0; a < truth.nAngles(); a++) {
            AngleParameters t = truth.angle(a), e = est.angle(a);
            // k and -k describe the same pattern (with conjugate phases).
            double sign = Math.signum(t.kx() * e.kx() + t.ky() * e.ky());
            double ekx = sign * e.kx(), eky = sign * e.ky();
            double dkBins = Math.hypot((ekx - t.kx()) * s.width(), (eky - t.ky()) * s.height());
            String where = "angle " + (a + 1) + ": true " + t + "\n  estimated " + e;
            assertTrue(dkBins < maxDkBins, where + "\n  k error " + dkBins + " bins");
            double dm = Math.abs(e.modulation() - t.modulation());
            assertTrue(dm < maxDm, where + "\n  modulation error " + dm);
            for (int p = 0; p < t.nPhases(); p++) {
                double ePhase = sign * e.phase(p);
                double atCentreEst = ePhase + 2 * Math.PI * (ekx * cx + eky * cy);
                double atCentreTrue = t.phase(p) + 2 * Math.PI * (t.kx() * cx + t.ky() * cy);
                double dCentre = Math.abs(EstimationMath.wrap(atCentreEst - atCentreTrue));
                assertTrue(dCentre < maxPhase, where + "\n  phase " + (p + 1) + " error at the field centre " + dCentre + " rad");
                double extrapolation = 2 * Math.PI * Math.hypot((ekx - t.kx()) * cx, (eky - t.ky()) * cy);
                double dOrigin = Math.abs(EstimationMath.wrap(ePhase - t.phase(p)));
                assertTrue(dOrigin < maxPhase + extrapolation, where + "\n  phase " + (p + 1) + " error at pixel (0,0) " + dOrigin + " rad");
            }
        }
    }
}
