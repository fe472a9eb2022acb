package org.lagsim.estimate;

import org.lagsim.batch.Sectioning;
import org.lagsim.check.PlotData;
import org.lagsim.check.Picture;
import org.lagsim.fpb.PngEncoder;
import org.lagsim.model.IlluminationParameters;
import org.lagsim.model.SimFrame;
import org.lagsim.recon.Background;
import org.lagsim.simulate.SimulatedStack;
import org.lagsim.simulate.SimulationSettings;
import org.lagsim.simulate.Simulator;

import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * Calibration of the out-of-focus measurement and of the automatic sectioning threshold
 * (docs/filters.md, "Measuring out-of-focus light"): thin samples (no layer) and thick ones (layers of
 * 0.3, 1 and 3x the in-focus light at 1, 2 and 5 um and the far-defocus limit) for the 60X water
 * lens (pattern at 0.67 of the cutoff), the 100X lens in SIM mode (0.78) and in TIRF-SIM (1.04),
 * three seeds, two sizes, four objects, 300 and 2000 photons; the pattern estimated from the data,
 * the fraction measured over the true camera offset and over the offset estimated from the data.
 * Prints one line per case and writes docs/images/out-of-focus-calibration.png. Run from the repository root:
 * <pre>java -cp target/test-classes:target/classes:$(cat cp.txt) org.lagsim.estimate.OutOfFocusCalibration</pre>
 */
public final class OutOfFocusCalibration {
    private static final SimulationSettings.Sample[] SAMPLES = {SimulationSettings.Sample.MIXED, SimulationSettings.Sample.FILAMENTS,
            SimulationSettings.Sample.BEADS, SimulationSettings.Sample.LINE_PAIRS};

    public static void main(String[] args) throws Exception {
        Path out = Paths.get(args.length > 0 ? args[0] : "docs/images");
        String[] lenses = {"water60x", "100x-sim", "tirf100x"};
        double[] depths = {1, 2, 5, Double.POSITIVE_INFINITY};
        double[] strengths = {0.3, 1, 3};
        List<double[]> rows = new ArrayList<>();   // lens, depth, strength, seed, size, photons, simulated, given, estimated
        int caseNo = 0;
        System.out.println("lens,defocus_um,strength,seed,size,photons,sample,simulated_flux_fraction,measured_flux_fraction_true_offset,simulated_above_floor,measured_above_floor,estimated_offset_adu");
        for (int li = 0; li < lenses.length; li++) {
            for (long seed = 1; seed <= 3; seed++) {
                List<double[]> cases = new ArrayList<>();
                cases.add(new double[] {0, 0});
                if (li < 2 || seed == 1) for (double z : depths) for (double s : strengths) cases.add(new double[] {z, s});
                for (double[] c : cases) {
                    int size = seed == 3 ? 256 : 128;
                    double photons = (caseNo % 2 == 0) ? 2000 : 300;
                    SimulationSettings.Sample sample = SAMPLES[caseNo % SAMPLES.length];
                    caseNo++;
                    SimulationSettings.Builder b = preset(lenses[li]).size(size).seed(100 * seed + caseNo).peakPhotons(photons).sample(sample);
                    if (c[1] > 0) {
                        if (Double.isInfinite(c[0])) b.outOfFocus(c[1]);
                        else b.defocusedLayer(c[1], c[0]);
                    }
                    SimulatedStack st = Simulator.simulate(b.build());
                    SimFrame f = st.frame(0);
                    double given = Double.NaN, estimated = Double.NaN, bg = Background.estimate(f);
                    try {
                        IlluminationParameters p = IlluminationEstimator.estimate(f, st.optics(), bg, EstimationSettings.DEFAULT);
                        OutOfFocusLight m = OutOfFocusLight.measure(f, st.optics(), bg, p);
                        given = OutOfFocusLight.measure(f, st.optics(), st.cameraOffset(), p).fluxFraction();
                        estimated = m.fraction();
                    } catch (NoPatternFoundException e) {
                        System.out.println("# no pattern found: " + e.getMessage());
                    }
                    double simFloor = simulatedAboveFloor(st);
                    rows.add(new double[] {li, c[0], c[1], seed, size, photons, st.outOfFocusFraction(), given, estimated, simFloor});
                    System.out.printf(Locale.ROOT, "%s,%s,%.1f,%d,%d,%.0f,%s,%.4f,%.4f,%.4f,%.4f,%.1f%n", lenses[li], Double.isInfinite(c[0]) ? "far" : String.valueOf(c[0]),
                            c[1], seed, size, photons, sample.name().toLowerCase(Locale.ROOT), st.outOfFocusFraction(), given, simFloor, estimated, bg);
                }
            }
        }
        // Thin samples as an instrument makes them: weak or uneven modulation, |k| and phase-step
        // errors, unequal angle brightness, bleaching during the acquisition, camera fixed pattern, few photons.
        for (int i = 0; i < 48; i++) {
            int li = i % 2;
            SimulationSettings.Builder b = preset(lenses[li]).size(i % 6 == 5 ? 256 : 128).seed(5000 + i).sample(SAMPLES[i % SAMPLES.length])
                    .peakPhotons(new double[] {100, 300, 1000, 5000}[i % 4]);
            switch (i % 8) {
                case 0: b.modulation(0.4); break;
                case 1: b.modulation(0.9, 0.6, 0.75); break;
                case 2: b.kFactors(0.985, 1, 1.015); break;
                case 3: b.phaseStepErrorRad(0.15); break;
                case 4: b.angleBrightness(1, 0.8, 1.1); break;
                case 5: b.bleachingPerPlane(0.01); break;
                case 6: b.fixedPattern(2, 1); break;
                default: b.offset(500); break;
            }
            SimulatedStack st = Simulator.simulate(b.build());
            SimFrame f = st.frame(0);
            double bg = Background.estimate(f), given = Double.NaN, estimated = Double.NaN;
            try {
                IlluminationParameters p = IlluminationEstimator.estimate(f, st.optics(), bg, EstimationSettings.DEFAULT);
                given = OutOfFocusLight.measure(f, st.optics(), st.cameraOffset(), p).fluxFraction();
                estimated = OutOfFocusLight.measure(f, st.optics(), bg, p).fraction();
            } catch (NoPatternFoundException e) {
                System.out.println("# no pattern found: " + e.getMessage());
            }
            rows.add(new double[] {li, 0, 0, 5000 + i, st.width(), st.settings().peakPhotons(), 0, given, estimated, 0});
            System.out.printf(Locale.ROOT, "%s,thin-imperfect-%d,0,%d,%d,%.0f,%s,0,%.4f,0,%.4f,%.1f%n", lenses[li], i % 8, 5000 + i, st.width(),
                    st.settings().peakPhotons(), st.settings().sample().name().toLowerCase(Locale.ROOT), given, estimated, bg);
        }
        real();
        summary(rows);
        plot(rows, out);
    }

    /** The real mitochondria stack of ../shared/data/real (a thin cell), when present. */
    private static void real() throws Exception {
        java.io.File f = new java.io.File("../shared/data/real/bsim-mito-cristae/raw_images.tif");
        if (!f.exists()) return;
        org.lagsim.ij.TiffIO.Image img = org.lagsim.ij.TiffIO.read(f);
        org.lagsim.optics.Optics o = new org.lagsim.optics.Optics(1.3, 569, 65);
        SimFrame frame = SimFrame.of(img.width(), img.height(), img.planes());
        IlluminationParameters p = IlluminationEstimator.estimate(frame, o, 100, EstimationSettings.DEFAULT);
        System.out.printf(Locale.ROOT, "# real bsim-mito-cristae: out-of-focus fraction %.4f over the given offset 100 ADU, %.4f over the estimated %.1f ADU%n",
                OutOfFocusLight.measure(frame, o, 100, p).fraction(), OutOfFocusLight.measure(frame, o, Background.estimate(frame), p).fraction(),
                Background.estimate(frame));
    }

    /** The simulated counterpart of the measured fraction: the noise-free out-of-focus light above its floor. */
    static double simulatedAboveFloor(SimulatedStack st) {
        float[] haze = st.outOfFocusRaw(), all = st.inFocusWidefieldRaw();
        for (int i = 0; i < all.length; i++) all[i] += haze[i];
        return OutOfFocusLight.aboveFloorOf(haze, all, st.width(), st.height(), st.optics());
    }

    static SimulationSettings.Builder preset(String lens) {
        if (lens.equals("100x-sim")) return SimulationSettings.preset("tirf100x").kFractionOfCutoff(0.78);
        return SimulationSettings.preset(lens);
    }

    private static void summary(List<double[]> rows) {
        double thinMax = Double.NEGATIVE_INFINITY, worstGiven = 0;
        double t = org.lagsim.estimate.OutOfFocusLight.SECTIONING_THRESHOLD;
        int thin = 0, falseOn = 0, thick = 0, falseOff = 0, thick1x = 0, falseOff1x = 0;
        for (double[] r : rows) {
            if (Double.isNaN(r[8])) continue;
            if (r[2] == 0) {
                thin++;
                thinMax = Math.max(thinMax, r[8]);
                if (r[8] >= t) falseOn++;
            } else {
                thick++;
                if (r[8] < t) falseOff++;
                if (r[2] >= 1) {
                    thick1x++;
                    if (r[8] < t) falseOff1x++;
                }
                worstGiven = Math.max(worstGiven, Math.abs(r[7] - r[6]));
            }
        }
        System.out.printf(Locale.ROOT, "# measurable thin cases %d, largest fraction %.3f, false on at %.2f: %d%n", thin, thinMax, t, falseOn);
        System.out.printf(Locale.ROOT, "# thick cases %d, false off %d; layers of 1x or more: %d, false off %d%n", thick, falseOff, thick1x, falseOff1x);
        System.out.printf(Locale.ROOT, "# largest |measured - simulated| over the true camera offset: %.3f%n", worstGiven);
    }

    private static void plot(List<double[]> rows, Path dir) throws Exception {
        PlotData d = new PlotData("out-of-focus-calibration", "Out-of-focus light: measured against simulated",
                "simulated (share of all light, or above the floor)", "measured", false);
        int[] colours = {0x1f77b4, 0xd62728};
        String[] names = {"60X", "100X SIM"};
        for (int li = 0; li < 2; li++) {
            for (int which = 0; which < 2; which++) {
                List<double[]> pts = new ArrayList<>();
                for (double[] r : rows) if (r[0] == li && !Double.isNaN(r[7 + which])) pts.add(new double[] {which == 0 ? r[6] : r[9], r[7 + which]});
                double[] x = new double[pts.size()], y = new double[pts.size()];
                for (int i = 0; i < x.length; i++) { x[i] = pts.get(i)[0]; y[i] = pts.get(i)[1]; }
                int rgb = which == 0 ? colours[li] : (colours[li] & 0xfefefe) >> 1 | 0x808080;
                d.points(names[li] + (which == 0 ? ": share, offset known" : ": above floor"), x, y, rgb);
            }
        }
        d.line("equal", new double[] {0, 0.8}, new double[] {0, 0.8}, 0x000000);
        d.line(String.format(Locale.ROOT, "threshold %.2f", org.lagsim.estimate.OutOfFocusLight.SECTIONING_THRESHOLD), new double[] {0, 0.8},
                new double[] {org.lagsim.estimate.OutOfFocusLight.SECTIONING_THRESHOLD, org.lagsim.estimate.OutOfFocusLight.SECTIONING_THRESHOLD}, 0x2ca02c);
        Picture p = d.render(720, 480);
        Files.createDirectories(dir);
        try (OutputStream o = Files.newOutputStream(dir.resolve("out-of-focus-calibration.png"))) {
            PngEncoder.write(p.rgb(), p.width(), p.height(), false, o);
        }
        System.out.println("# wrote " + dir.resolve("out-of-focus-calibration.png"));
    }
}
