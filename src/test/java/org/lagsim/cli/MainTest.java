package org.lagsim.cli;

import ij.ImagePlus;
import ij.io.FileSaver;
import ij.io.Opener;
import ij.process.ColorProcessor;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lagsim.estimate.ParametersJson;
import org.lagsim.ij.TiffIO;
import org.lagsim.model.IlluminationParameters;
import org.lagsim.simulate.SimulatedStack;
import org.lagsim.simulate.SimulationSettings;
import org.lagsim.simulate.Simulator;
import org.lagsim.testdata.BadInputs;

import java.io.ByteArrayOutputStream;
import java.io.File;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;

import static org.junit.jupiter.api.Assertions.*;

class MainTest {
    @TempDir
    Path dir;

    record Result(int code, String out, String err) {}

    static Result run(String... args) {
        ByteArrayOutputStream o = new ByteArrayOutputStream(), e = new ByteArrayOutputStream();
        int code = Main.run(args, new PrintStream(o, true, StandardCharsets.UTF_8), new PrintStream(e, true, StandardCharsets.UTF_8));
        return new Result(code, o.toString(StandardCharsets.UTF_8), e.toString(StandardCharsets.UTF_8));
    }

    private File rawStack(String name, int size, int frames) throws Exception {
        SimulatedStack s = Simulator.simulate(SimulationSettings.preset("tirf100x").size(size).frames(frames).seed(3).build());
        File f = dir.resolve(name).toFile();
        TiffIO.writeUint16(f, s.rawPlanes(), size, size, 65);
        return f;
    }

    private File floatStack(String name, int w, int h, int planes, float value, boolean withNaN) throws Exception {
        float[][] p = new float[planes][w * h];
        java.util.Random r = new java.util.Random(1);
        for (float[] plane : p) for (int i = 0; i < plane.length; i++) plane[i] = Float.isNaN(value) ? 100 + 50 * r.nextFloat() : value;
        if (withNaN) p[4][77] = Float.NaN;
        File f = dir.resolve(name).toFile();
        TiffIO.writeFloat(f, p, w, h, 65);
        return f;
    }

    /** Runs a command that must fail with exit code 1, a message with every key phrase, and the input untouched. */
    private void assertRejected(File input, String[] args, String... phrases) throws Exception {
        byte[] before = Files.readAllBytes(input.toPath());
        long mtime = input.lastModified();
        Result r = run(args);
        assertEquals(1, r.code(), "exit code; stderr: " + r.err());
        for (String ph : phrases) assertTrue(r.err().toLowerCase().contains(ph.toLowerCase()), "message should contain '" + ph + "': " + r.err());
        assertArrayEquals(before, Files.readAllBytes(input.toPath()), "input bytes unchanged");
        assertEquals(mtime, input.lastModified(), "input not rewritten");
        File out = dir.resolve("out.tif").toFile();
        assertFalse(out.exists() && !out.equals(input), "no output written for rejected input");
    }

    private String[] reconstruct(File in, String... extra) {
        String[] base = {"reconstruct", "--input", in.getPath(), "--output", dir.resolve("out.tif").toString(), "--na", "1.49", "--emission", "525"};
        String[] all = Arrays.copyOf(base, base.length + extra.length);
        System.arraycopy(extra, 0, all, base.length, extra.length);
        return all;
    }

    @Test
    void attenuationWithAPatternBeyondTheCutoffIsWarnedInTheReportAndTheInfo() throws Exception {
        File tirf = rawStack("tirf.tif", 128, 1);
        Result r = run(reconstruct(tirf, "--attenuation"));
        assertEquals(0, r.code(), r.err());
        assertTrue(r.out().contains("WARNING: channel 1: OTF attenuation with the pattern at 1.0") && r.out().contains("do not overlap the notch"), r.out());
        String info = TiffIO.read(dir.resolve("out.tif").toFile()).info();
        assertTrue(info != null && info.contains("OTF attenuation with the pattern at"), "the warning belongs in the result's Info too: " + info);
        Result plain = run(reconstruct(tirf));
        assertFalse(plain.out().contains("OTF attenuation with"), plain.out());

        SimulatedStack s = Simulator.simulate(SimulationSettings.preset("water60x").size(128).seed(3).build());
        File water = dir.resolve("water.tif").toFile();
        TiffIO.writeUint16(water, s.rawPlanes(), 128, 128, 108);
        Result w = run("reconstruct", "--input", water.getPath(), "--output", dir.resolve("w.tif").toString(), "--na", "1.2", "--emission", "600", "--attenuation");
        assertEquals(0, w.code(), w.err());
        assertFalse(w.out().contains("OTF attenuation with"), "a 60X water pattern (0.67x the cutoff) overlaps the notch: " + w.out());
    }

    @Test
    void planeCountNotAMultipleOfNineIsRejected() throws Exception {
        File in = floatStack("ten.tif", 64, 64, 10, Float.NaN, false);
        assertRejected(in, reconstruct(in), "10 planes", "multiple of 9", "3 angles x 3 phases");
        assertRejected(in, new String[] {"widefield", "--input", in.getPath(), "--output", dir.resolve("out.tif").toString()}, "multiple of 9");
    }

    @Test
    void fieldSmallerThan64PxIsRejected() throws Exception {
        File in = floatStack("small.tif", 32, 40, 9, Float.NaN, false);
        assertRejected(in, reconstruct(in), "32x40", "smaller than 64", "larger region");
    }

    @Test
    void rgbImageIsRejected() throws Exception {
        File in = dir.resolve("rgb.tif").toFile();
        new FileSaver(new ImagePlus("rgb", new ColorProcessor(128, 128))).saveAsTiff(in.getPath());
        assertRejected(in, reconstruct(in), "is an RGB (colour) image", "camera's original TIFF");
    }

    @Test
    void nanValuesAreRejected() throws Exception {
        File in = floatStack("nan.tif", 64, 64, 9, Float.NaN, true);
        assertRejected(in, reconstruct(in), "plane 5", "NaN", "replace");
        assertRejected(in, new String[] {"estimate", "--input", in.getPath(), "--na", "1.49", "--emission", "525"}, "NaN");
    }

    @Test
    void blankImageIsRejected() throws Exception {
        File in = floatStack("blank.tif", 64, 64, 9, 0f, false);
        assertRejected(in, reconstruct(in), "blank", "raw SIM images");
    }

    @Test
    void nonsensicalOpticsAreRejected() throws Exception {
        File in = rawStack("raw.tif", 64, 1);
        String out = dir.resolve("out.tif").toString();
        assertRejected(in, new String[] {"reconstruct", "--input", in.getPath(), "--output", out, "--na", "14.9", "--emission", "525"}, "NA 14.9", "refractive index of oil");
        assertRejected(in, new String[] {"reconstruct", "--input", in.getPath(), "--output", out, "--na", "1.49", "--emission", "0.525"}, "emission wavelength", "in nm");
        assertRejected(in, new String[] {"reconstruct", "--input", in.getPath(), "--output", out, "--na", "1.49", "--emission", "525", "--pixel", "0.065"},
                "pixel size", "in nm");
        assertRejected(in, new String[] {"estimate", "--input", in.getPath(), "--na", "-1", "--emission", "525"}, "NA -1");
    }

    @Test
    void missingPixelSizeWithoutCalibrationIsRejected() throws Exception {
        File in = dir.resolve("uncal.tif").toFile();
        SimulatedStack s = Simulator.simulate(SimulationSettings.preset("tirf100x").size(64).seed(2).build());
        TiffIO.writeFloat(in, s.rawPlanes(), 64, 64, Double.NaN);
        assertRejected(in, reconstruct(in), "no pixel size", "--pixel");
    }

    @Test
    void outputEqualToInputIsRefusedAndTheInputSurvives() throws Exception {
        File in = rawStack("raw.tif", 64, 1);
        String same = dir.resolve("sub/../raw.tif").toString();
        assertRejected(in, new String[] {"reconstruct", "--input", in.getPath(), "--output", same, "--na", "1.49", "--emission", "525"},
                "is the input file", "another output name");
        assertRejected(in, new String[] {"widefield", "--input", in.getPath(), "--output", in.getPath()}, "is the input file");
        assertRejected(in, new String[] {"estimate", "--input", in.getPath(), "--na", "1.49", "--emission", "525", "--params-out", in.getPath()},
                "is the input file");
    }

    @Test
    void badFilterSettingsAreInputErrors() throws Exception {
        File in = rawStack("raw.tif", 64, 1);
        assertRejected(in, reconstruct(in, "--wiener", "-1"), "Wiener parameter");
        assertRejected(in, reconstruct(in, "--filter", "rl", "--attenuation"), "cannot be combined with RL out");
        assertRejected(in, reconstruct(in, "--filter", "magic"), "unknown filter scheme");
    }

    @Test
    void usageErrorsExitWithTwoAndNameTheProblem() throws Exception {
        File in = rawStack("raw.tif", 64, 1);
        Result r = run(reconstruct(in, "--wiener"));
        assertEquals(2, r.code());
        assertTrue(r.err().contains("--wiener needs a value"), r.err());
        r = run(reconstruct(in, "--frobnicate", "3"));
        assertEquals(2, r.code());
        assertTrue(r.err().contains("unknown option --frobnicate") && r.err().contains("usage:"), r.err());
        r = run(reconstruct(in, "--threads", "many"));
        assertEquals(2, r.code());
        assertTrue(r.err().contains("--threads expects a whole number"), r.err());
        r = run("reconstruct", "--input", in.getPath());
        assertEquals(2, r.code());
        assertTrue(r.err().contains("missing --output"), r.err());
        r = run("recontsruct");
        assertEquals(2, r.code());
        assertTrue(r.err().contains("unknown command"), r.err());
        assertEquals(2, run().code());
        assertEquals(0, run("reconstruct", "--help").code());
    }

    @Test
    void simulateWritesRawTruthAndParametersWithCalibration() throws Exception {
        Path out = dir.resolve("sim");
        Result r = run("simulate", "--preset", "water60x", "--width", "96", "--height", "80", "--frames", "2", "--photons", "500", "--seed", "4",
                "--out", out.toString());
        assertEquals(0, r.code(), r.err());
        ImagePlus raw = new Opener().openImage(out.resolve("raw.tif").toString());
        assertEquals(18, raw.getStackSize());
        assertEquals(96, raw.getWidth());
        assertEquals(80, raw.getHeight());
        assertEquals(16, raw.getBitDepth());
        assertEquals(0.108, raw.getCalibration().pixelWidth, 1e-6);
        assertEquals("micron", raw.getCalibration().getUnit());
        ImagePlus truth = new Opener().openImage(out.resolve("truth.tif").toString());
        assertEquals(2, truth.getStackSize());
        assertEquals(192, truth.getWidth());
        assertEquals(160, truth.getHeight());
        assertEquals(0.054, truth.getCalibration().pixelWidth, 1e-6);
        IlluminationParameters p = ParametersJson.read(out.resolve("params.json"));
        SimulatedStack same = Simulator.simulate(SimulationSettings.preset("water60x").size(96, 80).frames(2).peakPhotons(500).seed(4).build());
        for (int a = 0; a < 3; a++) {
            assertEquals(same.parameters().angle(a).kx(), p.angle(a).kx(), 1e-12);
            assertArrayEquals(same.parameters().angle(a).phases(), p.angle(a).phases(), 1e-12);
        }
        assertArrayEquals(same.rawPlanes()[10], TiffIO.read(out.resolve("raw.tif").toFile()).planes()[10]);
    }

    @Test
    void widefieldSumsTheNinePlanesOfEachFrame() throws Exception {
        File in = rawStack("raw.tif", 64, 2);
        File out = dir.resolve("wf.tif").toFile();
        Result r = run("widefield", "--input", in.getPath(), "--output", out.getPath(), "--background", "100");
        assertEquals(0, r.code(), r.err());
        TiffIO.Image wf = TiffIO.read(out), raw = TiffIO.read(in);
        assertEquals(2, wf.nPlanes());
        assertEquals(65, wf.pixelNm(), 1e-4);
        double sum = -900;
        for (int k = 9; k < 18; k++) sum += raw.planes()[k][123];
        assertEquals(sum, wf.planes()[1][123], 1e-3);
    }

    @Test
    void sectioningWritesOneRawSizedPlanePerFrame() throws Exception {
        File in = rawStack("raw.tif", 64, 2);
        File out = dir.resolve("os.tif").toFile();
        Result r = run("sectioning", "--input", in.getPath(), "--output", out.getPath(), "--na", "1.49", "--emission", "525",
                "--method", "homodyne", "--angle", "2");
        assertEquals(0, r.code(), r.err());
        TiffIO.Image os = TiffIO.read(out);
        assertEquals(2, os.nPlanes());
        assertEquals(64, os.width());
        assertEquals(65, os.pixelNm(), 1e-4);
        assertRejected(in, new String[] {"sectioning", "--input", in.getPath(), "--output", dir.resolve("x.tif").toString(), "--na", "1.49",
                "--emission", "525", "--method", "guess"}, "unknown sectioning method", "square-law or homodyne");
    }

    @Test
    void estimationFrameOutsideTheStackIsRejected() throws Exception {
        File in = rawStack("raw.tif", 64, 2);
        assertRejected(in, reconstruct(in, "--estimate-frame", "3"), "--estimate-frame 3", "1..2");
    }

    /** Runs simulate, then estimate on its raw.tif, and returns the worst k error in raw Fourier pixels. */
    private double estimatedKError(String preset, int size, String na, String emission, String... extra) throws Exception {
        Path sim = dir.resolve(preset + size);
        assertEquals(0, run("simulate", "--preset", preset, "--size", "" + size, "--seed", "5", "--out", sim.toString()).code());
        File params = dir.resolve(preset + size + ".json").toFile();
        String[] base = {"estimate", "--input", sim.resolve("raw.tif").toString(), "--na", na, "--emission", emission, "--params-out", params.getPath()};
        String[] args = Arrays.copyOf(base, base.length + extra.length);
        System.arraycopy(extra, 0, args, base.length, extra.length);
        Result r = run(args);
        assertEquals(0, r.code(), r.err());
        assertTrue(r.out().contains("detection score"), r.out());
        IlluminationParameters est = ParametersJson.read(params.toPath()), truth = ParametersJson.read(sim.resolve("params.json"));
        double worst = 0;
        for (int a = 0; a < 3; a++)
            worst = Math.max(worst, size * Math.hypot(est.angle(a).kx() - truth.angle(a).kx(), est.angle(a).ky() - truth.angle(a).ky()));
        return worst;
    }

    @Test
    void lensPresetSetsTheOpticsAndTheReportComparesWithTableTwoOne() throws Exception {
        Path sim = dir.resolve("lens");
        assertEquals(0, run("simulate", "--preset", "tirf100x", "--size", "128", "--seed", "3", "--out", sim.toString()).code());
        String in = sim.resolve("raw.tif").toString();
        // The 100X TIRF-SIM grating gives 2.04 (Table 2.1): the simulated pattern matches, no gain warning.
        Result right = run("estimate", "--input", in, "--lens", "100x", "--slm", "tirf-sim", "--emission", "525");
        assertEquals(0, right.code(), right.err());
        assertTrue(right.out().contains("NA=1.490") && right.out().contains("expected resolution gain 2.04"), right.out());
        assertFalse(right.out().contains("resolution gain of"), right.out());
        // Claiming the normal SIM grating (1.78) must be flagged.
        Result wrong = run("estimate", "--input", in, "--lens", "100x", "--slm", "sim", "--emission", "525");
        assertEquals(0, wrong.code(), wrong.err());
        assertTrue(wrong.out().contains("WARNING") && wrong.out().contains("1.78 is expected"), wrong.out());
        Result bad = run("estimate", "--input", in, "--lens", "40x", "--emission", "525");
        assertEquals(1, bad.code());
        assertTrue(bad.err().contains("60x or 100x"), bad.err());
    }

    @Test
    void estimateRecoversTheWater60xPattern() throws Exception {
        double e = estimatedKError("water60x", 128, "1.2", "600");
        assertTrue(e < 0.05, "k error " + e + " raw Fourier pixels");
    }

    /** A pattern beyond the widefield cutoff, searched over the whole spectrum without an expected k. */
    @Test
    void estimateRecoversTheTirfPatternBeyondTheCutoffWithoutHints() throws Exception {
        double e = estimatedKError("tirf100x", 256, "1.49", "525");
        assertTrue(e < 0.05, "k error " + e + " raw Fourier pixels");
    }

    /**
     * At 128 px the band overlap is small; EstimatorAccuracyTest owns the accuracy bound there. This
     * checks the failure mode seen before: locking onto a low-frequency object peak tens of bins away.
     */
    @Test
    void estimateFindsTheTirfPeakOnA128PxField() throws Exception {
        double e = estimatedKError("tirf100x", 128, "1.49", "525");
        assertTrue(e < 0.5, "k error " + e + " raw Fourier pixels");
    }

    @Test
    void reconstructWritesTwiceSampledFramesWithHalvedPixelSize() throws Exception {
        SimulatedStack truth = Simulator.simulate(SimulationSettings.preset("water60x").size(128).frames(2).seed(3).build());
        File in = dir.resolve("raw.tif").toFile();
        TiffIO.writeUint16(in, truth.rawPlanes(), 128, 128, 108);
        File out = dir.resolve("sim.tif").toFile();
        File params = dir.resolve("p.json").toFile();
        Result r = run("reconstruct", "--input", in.getPath(), "--output", out.getPath(), "--na", "1.2", "--emission", "600",
                "--threads", "2", "--params-out", params.getPath());
        assertEquals(0, r.code(), r.err());
        TiffIO.Image sim = TiffIO.read(out);
        assertEquals(2, sim.nPlanes());
        assertEquals(256, sim.width());
        assertEquals(256, sim.height());
        assertEquals(54, sim.pixelNm(), 1e-3);
        IlluminationParameters est = ParametersJson.read(params.toPath());
        for (int a = 0; a < 3; a++) {
            double dk = Math.hypot(est.angle(a).kx() - truth.parameters().angle(a).kx(), est.angle(a).ky() - truth.parameters().angle(a).ky());
            assertTrue(dk * 128 < 0.05, "k error of angle " + (a + 1) + ": " + dk * 128 + " Fourier pixels");
        }
        assertTrue(r.out().contains("modulation"), r.out());
        // Both frames show the same object: the reconstruction must beat the upsampled widefield against the truth.
        float[] wf = new float[128 * 128];
        for (int k = 0; k < 9; k++) for (int i = 0; i < wf.length; i++) wf[i] += truth.rawPlanes()[9 + k][i];
        float[] t = truth.truth(1);
        double eSim = org.lagsim.simulate.Metrics.nrmsAfterAffineFit(sim.planes()[1], t, 256, 256, 16);
        double eWf = org.lagsim.simulate.Metrics.nrmsAfterAffineFit(org.lagsim.simulate.Metrics.upsample2x(wf, 128, 128), t, 256, 256, 16);
        assertTrue(eSim < eWf, "SIM error " + eSim + " vs widefield " + eWf);
    }

    @Test
    void reconstructWithGivenParametersSkipsEstimation() throws Exception {
        Path sim = dir.resolve("sim");
        assertEquals(0, run("simulate", "--preset", "tirf100x", "--size", "96", "--out", sim.toString()).code());
        File out = dir.resolve("rec.tif").toFile();
        Result r = run("reconstruct", "--input", sim.resolve("raw.tif").toString(), "--output", out.getPath(), "--na", "1.49", "--emission", "525",
                "--params-in", sim.resolve("params.json").toString(), "--background", "100");
        assertEquals(0, r.code(), r.err());
        assertTrue(r.out().contains("parameters from"), r.out());
        assertEquals(192, TiffIO.read(out).width());
    }

    private static void assertFinite(File f, int planes) throws Exception {
        try (org.lagsim.io.TiffFile t = org.lagsim.io.TiffFile.open(f.toPath())) {
            assertEquals(planes, t.nPlanes());
            for (int k = 0; k < planes; k++) for (float v : t.plane(k)) assertTrue(Float.isFinite(v), "plane " + k + " has " + v);
        }
    }

    @Test
    void usableOdditiesGiveAWarningAndAFiniteResult() throws Exception {
        float[][] p = org.lagsim.testdata.BadInputs.planes(2, 11);
        // 64-bit float, offset already subtracted (negative values), from another program
        Path f64 = new org.lagsim.testdata.TinyTiff().size(BadInputs.SIZE, BadInputs.SIZE).planes(18).type(64, 3).write(dir.resolve("f64.tif"), (k, i) -> p[k][i] - 100.5);
        File out = dir.resolve("f64_SIM.tif").toFile();
        Result r = run("reconstruct", "--input", f64.toString(), "--output", out.getPath(), "--na", "1.49", "--emission", "525", "--pixel", "65",
                "--background", "0");
        assertEquals(0, r.code(), r.err());
        assertTrue(r.out().contains("WARNING: f64.tif holds 64-bit float planes: read as 32-bit float"), r.out());
        assertTrue(r.out().contains("has negative values (down to") && r.out().contains("negative values in 2 of 2 frame(s)"), r.out());
        assertFinite(out, 2);
        // 16-bit with clipped pixels
        p[3][100] = 65535;
        p[12][7] = 65535;
        File sat = dir.resolve("sat.tif").toFile();
        TiffIO.writeUint16(sat, p, BadInputs.SIZE, BadInputs.SIZE, 65);
        File satOut = dir.resolve("sat_SIM.tif").toFile();
        r = run("reconstruct", "--input", sat.getPath(), "--output", satOut.getPath(), "--na", "1.49", "--emission", "525");
        assertEquals(0, r.code(), r.err());
        assertTrue(r.out().contains("frame 1, plane 4 (angle 2, phase 1; stack plane 4) has 1 saturated pixel(s) (at the camera maximum 65535)"), r.out());
        assertTrue(r.out().contains("saturated pixels in 2 of 2 frame(s)"), r.out());
        assertFinite(satOut, 2);
    }

    @Test
    void anEarlierResultIsReplacedWithALineOrKeptWhenAsked() throws Exception {
        File in = rawStack("raw.tif", 128, 1);
        File out = dir.resolve("out.tif").toFile(), params = dir.resolve("p.json").toFile();
        String[] args = reconstruct(in, "--params-out", params.getPath());
        Result first = run(args);
        assertEquals(0, first.code(), first.err());
        assertFalse(first.out().contains("replacing earlier result"), first.out());
        assertEquals("rw-r--r--", java.nio.file.attribute.PosixFilePermissions.toString(Files.getPosixFilePermissions(params.toPath())), "JSON like TIFFs");
        assertEquals("rw-r--r--", java.nio.file.attribute.PosixFilePermissions.toString(Files.getPosixFilePermissions(out.toPath())));
        Result again = run(args);
        assertTrue(again.out().contains("replacing earlier result out.tif") && again.out().contains("replacing earlier result p.json"), again.out());
        byte[] kept = Files.readAllBytes(out.toPath());
        Files.setLastModifiedTime(out.toPath(), java.nio.file.attribute.FileTime.fromMillis(1_000_000_000_000L));
        Result keep = run(reconstruct(in, "--keep-existing"));
        assertEquals(0, keep.code(), keep.err());
        assertTrue(keep.out().contains("keep existing: " + out + " is already there"), keep.out());
        assertArrayEquals(kept, Files.readAllBytes(out.toPath()));
        assertEquals(1_000_000_000_000L, Files.getLastModifiedTime(out.toPath()).toMillis());
    }
}
