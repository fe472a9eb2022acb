package org.lagsim.estimate;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.lagsim.model.AngleParameters;
import org.lagsim.model.IlluminationParameters;
import org.lagsim.model.SimFrame;
import org.lagsim.optics.Optics;
import org.lagsim.recon.Background;
import org.lagsim.simulate.SimulatedStack;
import org.lagsim.simulate.SimulationSettings;
import org.lagsim.simulate.Simulator;
import org.lagsim.testdata.PatternFreeStacks;

import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * Acquisitions unlike the simulator's defaults, as other microscopes make them, each over three
 * seeds: every angle must be found with the right k (within 0.2 raw bins on 128 px fields, 0.13
 * measured at 150 photons with the NA 0.1 off; 0.25 on the 84 px line-pair target: over seeds 1-10
 * with the three optics below the k error has a median of 0.022-0.027 bins and a worst case of
 * 0.094-0.199; 0.37 before the refinement-bias correction had to improve the match to be kept),
 * and the modulation must be within 0.1 of the truth (0.05 on the 84 px line-pair target: 0.770-0.825
 * measured for a true 0.8 over seeds 1-10; 0.63-0.78 before the modelled band of ModelBand).
 */
class HardCasesTest {

    static SimulationSettings.Builder hard(String name) {
        switch (name) {
            case "line-pair target, 84 px":
                return SimulationSettings.preset("tirf100x").size(84).sample(SimulationSettings.Sample.LINE_PAIRS).peakPhotons(1000);
            case "sCMOS fixed pattern, full 16-bit":
                return SimulationSettings.builder().optics(1.42, 520, 65).kFractionOfCutoff(1.02).size(128).peakPhotons(150).readNoise(1.6).fixedPattern(3, 2);
            case "one angle 1.3x brighter":
                return SimulationSettings.preset("tirf100x").size(128).peakPhotons(2000).angleBrightness(1.3, 1, 1);
            case "5 % |k| spread":
                return SimulationSettings.preset("water60x").size(128).peakPhotons(1000).kFactors(0.975, 1.0, 1.025);
            case "uneven phase steps":
                return SimulationSettings.preset("water60x").size(128).peakPhotons(2000).phaseStepErrorRad(0.5);
            default:
                throw new IllegalArgumentException(name);
        }
    }

    @ParameterizedTest(name = "{0}, NA {1}, emission {2} nm off")
    @CsvSource({
        "'line-pair target, 84 px', 0, 0", "'line-pair target, 84 px', -0.1, 0", "'line-pair target, 84 px', 0.1, 30",
        "'sCMOS fixed pattern, full 16-bit', 0, 0", "'sCMOS fixed pattern, full 16-bit', -0.1, 0", "'sCMOS fixed pattern, full 16-bit', 0.1, 0",
        "'sCMOS fixed pattern, full 16-bit', 0, -30", "'sCMOS fixed pattern, full 16-bit', 0, 30",
        "'one angle 1.3x brighter', 0, 0", "'5 % |k| spread', 0, 0", "'5 % |k| spread', -0.1, -30", "'uneven phase steps', 0, 0"})
    void findsTheRightPattern(String name, double naOff, double emissionOff) {
        for (long seed = 1; seed <= 3; seed++) {
            SimulatedStack s = Simulator.simulate(hard(name).seed(seed).build());
            SimFrame f = s.frame(0);
            double bg = s.cameraOffset();
            if (name.contains("16-bit")) {
                f = PatternFreeStacks.toFull16Bit(f);
                bg = Background.estimate(f);
            }
            Optics o = s.optics(), given = new Optics(o.na() + naOff, o.emissionNm() + emissionOff, o.pixelNm());
            EstimationResult r = IlluminationEstimator.estimateDetailed(f, given, bg, EstimationSettings.DEFAULT);
            assertTrue(r.allFound(), name + ", seed " + seed + ": " + r.noPatternMessage());
            double maxBins = s.width() < 100 ? 0.25 : 0.2;
            // The modulation depends on the OTF given, so it is checked with the true optics only.
            // One angle 1.3x brighter: each angle's m against its own planes, within 0.05 (0.94 / 0.72 / 0.73 against the mean of all planes).
            double maxDm = naOff != 0 || emissionOff != 0 ? 1 : name.startsWith("line-pair") ? 0.05 : name.startsWith("one angle") ? 0.05 : 0.1;
            assertMatches(name + ", seed " + seed, s, r.parameters(), maxBins, maxDm);
        }
    }

    /**
     * The 84 px line-pair target at high photon counts, where the object's own periodic spectrum,
     * not noise, sets the floor of the correlation maps. With the coarse search's whitened map
     * broken (packed with the OTF-weighted zero order into one transform) the true peaks at 1e6
     * photons, seed 2, scored below the object's in every angle and angle 1 was "found" 9.9 bins
     * off; with the map fixed every angle is found, k within 0.050 bins (seeds 1-3, 1e4 and 1e6 photons; bound 0.075).
     */
    @ParameterizedTest(name = "{0} photons")
    @CsvSource({"1e4", "1e6"})
    void theLinePairTargetAtHighPhotonCountsGivesTheRightPattern(double photons) {
        for (long seed = 1; seed <= 3; seed++) {
            SimulatedStack s = Simulator.simulate(hard("line-pair target, 84 px").peakPhotons(photons).seed(seed).build());
            EstimationResult r = IlluminationEstimator.estimateDetailed(s.frame(0), s.optics(), s.cameraOffset(), EstimationSettings.DEFAULT);
            assertTrue(r.allFound(), "seed " + seed + ": " + r.noPatternMessage());
            for (int a = 0; a < s.nAngles(); a++) {
                AngleParameters t = s.parameters().angle(a), e = r.parameters().angle(a);
                double sign = Math.signum(t.kx() * e.kx() + t.ky() * e.ky());
                double dk = Math.hypot((sign * e.kx() - t.kx()) * s.width(), (sign * e.ky() - t.ky()) * s.height());
                assertTrue(dk < 0.075, photons + " photons, seed " + seed + ", angle " + (a + 1) + ": found, but k is " + dk + " bins off\n  true " + t + "\n  estimated " + e);
            }
        }
    }

    /**
     * Angle 2 also carries a stray, stronger pattern (a spurious diffraction order: 30 degrees off
     * and 25 % finer): its strongest peak is the stray one, but only the true pattern fits the other
     * two angles, so that one must be chosen.
     */
    @org.junit.jupiter.api.Test
    void aStrayPatternInOneAngleLosesToTheOneThatFitsTheOthers() {
        for (long seed = 1; seed <= 3; seed++) {
            SimulationSettings.Builder b = SimulationSettings.preset("water60x").size(128).peakPhotons(2000).exactDirectionsDeg(12, 72, 132).seed(seed);
            SimulatedStack truth = Simulator.simulate(b.modulation(0.8, 0.3, 0.8).build());
            SimulatedStack stray = Simulator.simulate(b.modulation(0.8, 1.0, 0.8).exactDirectionsDeg(12, 102, 132).kFactors(1, 1.25, 1).build());
            float[][] planes = new float[9][];
            for (int i = 0; i < 9; i++) {
                planes[i] = truth.frame(0).plane(i).clone();
                // Angle 2 sees both patterns, each with half the light.
                if (i / 3 == 1) for (int j = 0; j < planes[i].length; j++) planes[i][j] = (planes[i][j] + stray.frame(0).plane(i)[j]) / 2;
            }
            SimFrame f = SimFrame.of(128, 128, planes);
            EstimationResult r = IlluminationEstimator.estimateDetailed(f, truth.optics(), truth.cameraOffset(), EstimationSettings.DEFAULT);
            assertTrue(r.allFound(), "seed " + seed + ": " + r.noPatternMessage());
            assertTrue(r.notes().stream().anyMatch(n -> n.startsWith("angle 2: the strongest peak")), "seed " + seed + ": the stray peak should have been the strongest: " + r.notes());
            assertMatches("stray pattern in angle 2, seed " + seed, truth, r.parameters(), 0.2, 1);
        }
    }

    static void assertMatches(String where, SimulatedStack s, IlluminationParameters est, double maxBins, double maxDm) {
        for (int a = 0; a < s.nAngles(); a++) {
            AngleParameters t = s.parameters().angle(a), e = est.angle(a);
            double sign = Math.signum(t.kx() * e.kx() + t.ky() * e.ky());
            double dk = Math.hypot((sign * e.kx() - t.kx()) * s.width(), (sign * e.ky() - t.ky()) * s.height());
            assertTrue(dk < maxBins, where + ", angle " + (a + 1) + ": k error " + dk + " bins\n  true " + t + "\n  estimated " + e);
            assertTrue(Math.abs(e.modulation() - t.modulation()) < maxDm, where + ", angle " + (a + 1) + ": modulation " + e.modulation() + " vs " + t.modulation());
        }
    }
}
