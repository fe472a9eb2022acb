package org.lagsim.cli;

import org.lagsim.estimate.EstimationResult;
import org.lagsim.estimate.EstimationSettings;
import org.lagsim.estimate.IlluminationEstimator;
import org.lagsim.estimate.IlluminationParameters;
import org.lagsim.estimate.ParametersJson;
import org.lagsim.fourier.Fft2D;
import org.lagsim.ij.TiffIO;
import org.lagsim.optics.Lens;
import org.lagsim.optics.Optics;
import org.lagsim.optics.ResolutionTable;
import org.lagsim.optics.SlmMode;
import org.lagsim.recon.Background;
import org.lagsim.recon.FilterScheme;
import org.lagsim.recon.FilterSettings;
import org.lagsim.recon.ReconstructionPlan;
import org.lagsim.recon.Sectioning;
import org.lagsim.recon.SimFrame;
import org.lagsim.recon.Widefield;
import org.lagsim.simulate.SimulatedStack;
import org.lagsim.simulate.SimulationSettings;
import org.lagsim.simulate.Simulator;

import java.io.File;
import java.io.IOException;
import java.io.PrintStream;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;

/**
 * The command-line entry point of the jar: simulate, reconstruct, widefield, estimate, sectioning
 * and benchmark, headless, for scripts and clusters. Exit code 0 on success, 1 for bad input (the
 * message names the problem and the fix), 2 for usage errors. The input file is never written.
 */
public final class Main {
    private Main() {}

    private static final String COMMANDS =
            "usage: java -jar LAG_SIM-cli.jar <command> [options]   (<command> --help lists the options)\n"
                    + "  simulate     make a raw SIM stack with known truth and parameters\n"
                    + "  reconstruct  SIM reconstruction of every frame at 2x sampling\n"
                    + "  widefield    sum of the 9 raw images of every frame\n"
                    + "  estimate     illumination parameters and quality report of one frame\n"
                    + "  sectioning   optical sectioning from 3 phases, raw sampling\n"
                    + "  benchmark    timings of estimation and reconstruction on simulated series\n";

    public static void main(String[] args) {
        Fft2D.preferParallelFrames();
        int code = run(args, System.out, System.err);
        System.out.flush();
        System.exit(code);
    }

    /** Runs one command line and returns the exit code; used by main and by tests. */
    public static int run(String[] args, PrintStream out, PrintStream err) {
        if (args.length == 0 || args[0].equals("-h") || args[0].equals("--help") || args[0].equals("help")) {
            (args.length == 0 ? err : out).print(COMMANDS);
            return args.length == 0 ? CliException.USAGE : 0;
        }
        Options options = optionsFor(args[0]);
        if (options == null) {
            err.println("unknown command '" + args[0] + "'");
            err.print(COMMANDS);
            return CliException.USAGE;
        }
        try {
            Options.Parsed p = options.parse(args, 1);
            if (p.helpRequested()) {
                out.print(options.usage());
                return 0;
            }
            switch (args[0]) {
                case "simulate": simulate(p, out); break;
                case "reconstruct": reconstruct(p, out); break;
                case "widefield": widefield(p, out); break;
                case "estimate": estimate(p, out); break;
                case "sectioning": sectioning(p, out); break;
                default: Benchmark.run(p, out); break;
            }
            return 0;
        } catch (CliException e) {
            err.println("error: " + e.getMessage());
            if (e.usageText() != null) err.print(e.usageText());
            return e.exitCode();
        } catch (IllegalArgumentException | IOException e) {
            err.println("error: " + e.getMessage());
            return CliException.INPUT;
        } catch (UnsupportedOperationException e) {
            err.println("error: " + e.getMessage() + ": this build does not have that part yet");
            return CliException.INPUT;
        } catch (RuntimeException e) {
            err.println("error: unexpected failure, please report it with the command line: " + e);
            e.printStackTrace(err);
            return CliException.INPUT;
        } catch (OutOfMemoryError e) {
            err.println("error: out of memory: give Java more with java -Xmx8g -jar ..., or use fewer --threads");
            return CliException.INPUT;
        }
    }

    static Options optionsFor(String command) {
        switch (command) {
            case "simulate":
                return new Options("simulate", "Writes DIR/raw.tif (9 planes per frame), DIR/truth.tif (2x grid) and DIR/params.json.")
                        .value("--preset", "NAME", "tirf100x (default), water60x or nyquist")
                        .value("--size", "PX", "square field size (default 256)")
                        .value("--width", "PX", "field width (overrides --size)")
                        .value("--height", "PX", "field height (overrides --size)")
                        .value("--frames", "N", "time frames (default 1)")
                        .value("--photons", "P", "peak photons of the in-focus signal (default 2000)")
                        .value("--seed", "S", "random seed (default 1)")
                        .value("--sample", "TYPE", "beads, filaments or mixed (default)")
                        .value("--modulation", "M", "modulation depth of every angle (default 0.8)")
                        .value("--out-of-focus", "F", "out-of-focus light as a multiple of the in-focus light (default 0)")
                        .value("--read-noise", "E", "camera read noise in electrons (default 1.5)")
                        .value("--offset", "ADU", "camera offset (default 100)")
                        .value("--drift", "NM", "sample drift per frame in nm (default 0)")
                        .value("--bleach", "F", "fraction bleached per frame (default 0)")
                        .flag("--float", "write raw.tif as 32-bit float instead of 16-bit")
                        .value("--out", "DIR", "output folder (required)");
            case "reconstruct":
                return filterOptions(frameOptions(new Options("reconstruct",
                        "SIM reconstruction of every frame (one parameter estimate), 32-bit float output at 2x sampling.")
                        .value("--input", "FILE", "raw TIFF, 9 planes per frame, phases fastest then angles (required)")
                        .value("--output", "FILE", "output TIFF (required; never the input)")))
                        .value("--threads", "N", "frames reconstructed in parallel (default: all cores)")
                        .value("--params-in", "FILE", "use these parameters (JSON) instead of estimating")
                        .value("--params-out", "FILE", "write the parameters used (JSON)");
            case "widefield":
                return new Options("widefield", "Sum of the raw planes of every SIM frame, raw sampling.")
                        .value("--input", "FILE", "raw TIFF (required)")
                        .value("--output", "FILE", "output TIFF (required; never the input)")
                        .value("--background", "ADU", "camera offset subtracted from every raw plane (default: none)");
            case "estimate":
                return frameOptions(new Options("estimate", "Illumination parameters of one frame, with the quality report.")
                        .value("--input", "FILE", "raw TIFF (required)"))
                        .value("--params-out", "FILE", "write the parameters (JSON)");
            case "sectioning":
                return frameOptions(new Options("sectioning", "Optical sectioning from the 3 phases of each angle (thesis eq. 2.2, 2.3), raw sampling.")
                        .value("--input", "FILE", "raw TIFF (required)")
                        .value("--output", "FILE", "output TIFF (required; never the input)"))
                        .value("--method", "NAME", "square-law (default) or homodyne")
                        .value("--angle", "N", "angle 1..3, or all (default: average over angles)");
            case "benchmark":
                return filterOptions(Benchmark.options());
            default:
                return null;
        }
    }

    /** Optics, estimation frame and background: shared by every command that reads raw data. */
    private static Options frameOptions(Options o) {
        return o.value("--lens", "LENS", "LAG SIM lens preset: 60x (water, NA 1.2, 108 nm) or 100x (oil TIRF, NA 1.49, 65 nm); sets NA and pixel size unless given, and the expected gain")
                .value("--slm", "MODE", "SLM mode with --lens: sim (default) or tirf-sim, for the expected gain of Table 2.1")
                .value("--na", "NA", "numerical aperture, e.g. 1.49 (required without --lens)")
                .value("--emission", "NM", "emission wavelength in nm, e.g. 525 (required)")
                .value("--pixel", "NM", "pixel size at the sample in nm (default: from the TIFF calibration)")
                .value("--estimate-frame", "N", "frame whose parameters are used for all (1-based, default 1)")
                .value("--expected-k", "CYCLES", "expected pattern frequency in cycles/px, narrows the search")
                .value("--background", "ADU", "camera offset (default: estimated from the estimation frame)");
    }

    static Options filterOptions(Options o) {
        return o.value("--filter", "SCHEME", "wiener (default), rl, rl-wiener or rl-rl")
                .value("--wiener", "W", "Wiener parameter (default 0.05)")
                .value("--apo-cutoff", "C", "apodisation cutoff, 1 = widefield cutoff, 2 = full doubling (default 2)")
                .value("--apo-strength", "S", "apodisation strength (default 1)")
                .value("--rl-steps", "N", "Richardson-Lucy steps (default 5)")
                .flag("--attenuation", "OTF attenuation for optical sectioning")
                .value("--att-strength", "A", "attenuation strength 0..1 (default 0.995)")
                .value("--att-fwhm", "F", "attenuation FWHM in 1/um (default 1.2)");
    }

    static FilterSettings filters(Options.Parsed p) throws CliException {
        FilterSettings d = FilterSettings.DEFAULT;
        FilterSettings.Builder b = d.toBuilder()
                .wienerParameter(p.number("--wiener", d.wienerParameter()))
                .apoCutoff(p.number("--apo-cutoff", d.apoCutoff()))
                .apoStrength(p.number("--apo-strength", d.apoStrength()))
                .rlSteps(p.integer("--rl-steps", d.rlSteps()))
                .attenuation(p.flag("--attenuation"))
                .attStrength(p.number("--att-strength", d.attStrength()))
                .attFwhm(p.number("--att-fwhm", d.attFwhm()));
        if (p.has("--filter")) b.scheme(FilterScheme.parse(p.string("--filter", "")));
        return b.build();
    }

    // ---------------------------------------------------------------- simulate

    private static void simulate(Options.Parsed p, PrintStream out) throws CliException, IOException {
        File dir = new File(p.required("--out"));
        int size = p.integer("--size", 256);
        SimulationSettings.Builder b = SimulationSettings.preset(p.string("--preset", "tirf100x"))
                .size(p.integer("--width", size), p.integer("--height", size))
                .frames(p.integer("--frames", 1))
                .peakPhotons(p.number("--photons", 2000))
                .seed(p.integer("--seed", 1))
                .readNoise(p.number("--read-noise", 1.5))
                .offset(p.number("--offset", 100))
                .outOfFocus(p.number("--out-of-focus", 0))
                .drift(p.number("--drift", 0))
                .bleaching(p.number("--bleach", 0));
        if (p.has("--sample")) b.sample(SimulationSettings.Sample.parse(p.string("--sample", "")));
        if (p.has("--modulation")) b.modulation(p.number("--modulation", 0.8));
        SimulationSettings s = b.build();
        long t0 = System.nanoTime();
        SimulatedStack stack = Simulator.simulate(s);
        double seconds = (System.nanoTime() - t0) / 1e9;
        if (!dir.isDirectory() && !dir.mkdirs()) throw CliException.input("cannot create folder " + dir + ": check the path and permissions");
        int w = s.width(), h = s.height();
        float max = 0;
        for (float[] plane : stack.rawPlanes()) for (float v : plane) max = Math.max(max, v);
        File raw = new File(dir, "raw.tif");
        boolean asFloat = p.flag("--float") || max > 65535;
        if (asFloat) TiffIO.writeFloat(raw, stack.rawPlanes(), w, h, s.pixelNm());
        else TiffIO.writeUint16(raw, stack.rawPlanes(), w, h, s.pixelNm());
        float[][] truths = new float[s.frames()][];
        for (int t = 0; t < truths.length; t++) truths[t] = stack.truth(t);
        TiffIO.writeFloat(new File(dir, "truth.tif"), truths, 2 * w, 2 * h, s.pixelNm() / 2);
        if (s.outOfFocusFraction() > 0)
            TiffIO.writeFloat(new File(dir, "out-of-focus.tif"), new float[][] {stack.outOfFocus2x()}, 2 * w, 2 * h, s.pixelNm() / 2);
        ParametersJson.write(stack.parameters(), s.optics(), new File(dir, "params.json").toPath());
        out.println(s);
        out.println(Report.format(stack.parameters(), s.optics()));
        out.printf(Locale.ROOT, "simulated %d frame(s) of %dx%d px in %.2f s%n", s.frames(), w, h, seconds);
        out.println("wrote " + raw + " (" + stack.rawPlanes().length + " planes, " + (asFloat ? "32-bit float" : "16-bit") + ", ADU, offset "
                + s.offset() + "), " + new File(dir, "truth.tif") + " (2x grid), " + new File(dir, "params.json"));
    }

    // ---------------------------------------------------------------- raw input

    /** A raw stack checked for the problems users meet, cut into SIM frames. */
    static final class Raw {
        final File file;
        final TiffIO.Image image;
        final List<SimFrame> frames;

        Raw(File file, TiffIO.Image image, List<SimFrame> frames) {
            this.file = file;
            this.image = image;
            this.frames = frames;
        }
    }

    static Raw readRaw(Options.Parsed p) throws CliException, IOException {
        File in = new File(p.required("--input"));
        // Before any work: an output that would replace the input is refused outright.
        if (p.has("--output")) TiffIO.checkNotInput(new File(p.required("--output")), in);
        if (p.has("--params-out")) TiffIO.checkNotInput(new File(p.required("--params-out")), in);
        TiffIO.Image img = TiffIO.read(in);
        int n = img.nPlanes();
        if (n % 9 != 0)
            throw CliException.input(in + " has " + n + " planes, which is not a multiple of 9: a SIM frame needs 9 (3 angles x 3 phases, "
                    + "phases fastest then angles); check that this is the raw stack and that no planes were dropped or added");
        if (img.width() < 64 || img.height() < 64)
            throw CliException.input("field is " + img.width() + "x" + img.height() + " px, smaller than 64 px: SIM needs at least 64x64 px "
                    + "to find the pattern; use a larger region");
        List<SimFrame> frames = new ArrayList<>();
        for (int f = 0; f < n / 9; f++) {
            float[][] planes = new float[9][];
            System.arraycopy(img.planes(), 9 * f, planes, 0, 9);
            SimFrame frame = SimFrame.of(img.width(), img.height(), planes);
            try {
                frame.validateData();
            } catch (IllegalArgumentException e) {
                throw CliException.input("frame " + (f + 1) + ": " + e.getMessage());
            }
            frames.add(frame);
        }
        return new Raw(in, img, frames);
    }

    /** The --lens preset, or null when none is given. */
    static Lens lens(Options.Parsed p) throws CliException {
        if (!p.has("--lens")) return null;
        String v = p.required("--lens").trim().toLowerCase(Locale.ROOT);
        if (v.startsWith("60")) return Lens.WATER_60X;
        if (v.startsWith("100")) return Lens.TIRF_100X;
        throw CliException.input("--lens " + v + " is not a LAG SIM lens: use 60x or 100x, or give --na and --pixel");
    }

    /** Gain expected from Table 2.1 for --lens, --slm and the emission; NaN without --lens. */
    static double expectedGain(Options.Parsed p, Optics optics) throws CliException {
        Lens lens = lens(p);
        if (lens == null) return Double.NaN;
        SlmMode mode;
        try {
            mode = SlmMode.fromLabel(p.string("--slm", "sim"));
        } catch (IllegalArgumentException e) {
            throw CliException.input("--slm: " + e.getMessage());
        }
        return ResolutionTable.expectedGain(lens, optics.emissionNm(), mode);
    }

    static String expectedFrom(Options.Parsed p) throws CliException {
        Lens lens = lens(p);
        return lens == null ? "" : lens.label() + " lens in " + p.string("--slm", "sim").toUpperCase(Locale.ROOT) + " mode";
    }

    static Optics optics(Options.Parsed p, TiffIO.Image img) throws CliException {
        Lens lens = lens(p);
        double na = p.number("--na", lens == null ? Double.NaN : lens.na()), em = p.number("--emission", Double.NaN);
        if (Double.isNaN(na)) p.required("--na");
        if (Double.isNaN(em)) p.required("--emission");
        double px = p.number("--pixel", !Double.isNaN(img.pixelNm()) || lens == null ? img.pixelNm() : lens.pixelNm());
        if (Double.isNaN(px))
            throw CliException.input("the TIFF has no pixel size calibration: give --pixel NM (pixel size at the sample, e.g. 65)");
        return new Optics(na, em, px);
    }

    static int estimationFrame(Options.Parsed p, Raw raw) throws CliException {
        int f = p.integer("--estimate-frame", 1);
        if (f < 1 || f > raw.frames.size())
            throw CliException.input("--estimate-frame " + f + " is outside 1.." + raw.frames.size() + " (the stack has " + raw.frames.size() + " frames)");
        return f - 1;
    }

    static EstimationSettings estimationSettings(Options.Parsed p) throws CliException {
        double k = p.number("--expected-k", Double.NaN);
        return Double.isNaN(k) ? EstimationSettings.DEFAULT : EstimationSettings.DEFAULT.withExpectedK(k);
    }

    // ---------------------------------------------------------------- reconstruct

    private static void reconstruct(Options.Parsed p, PrintStream out) throws CliException, IOException {
        File output = new File(p.required("--output"));
        FilterSettings filters = filters(p);
        int threads = p.integer("--threads", Runtime.getRuntime().availableProcessors());
        if (threads < 1) throw CliException.input("--threads " + threads + " must be at least 1");
        Raw raw = readRaw(p);
        Optics optics = optics(p, raw.image);
        int ef = estimationFrame(p, raw);
        SimFrame ref = raw.frames.get(ef);
        double bg = p.has("--background") ? p.number("--background", 0) : Background.estimate(ref);
        long t0 = System.nanoTime();
        IlluminationParameters params;
        String report = null;
        if (p.has("--params-in")) {
            params = ParametersJson.read(new File(p.required("--params-in")).toPath());
            if (params.nAngles() != ref.nAngles())
                throw CliException.input(p.required("--params-in") + " has " + params.nAngles() + " angles, the data " + ref.nAngles());
            out.println("parameters from " + p.required("--params-in"));
        } else {
            EstimationResult r = IlluminationEstimator.estimateDetailed(ref, optics, bg, estimationSettings(p));
            params = r.parameters();
            out.printf(Locale.ROOT, "estimated on frame %d in %.0f ms%n", ef + 1, (System.nanoTime() - t0) / 1e6);
            report = Report.format(r, optics, expectedGain(p, optics), expectedFrom(p));
        }
        out.println(optics);
        out.printf(Locale.ROOT, "background %.2f ADU%s%n", bg, p.has("--background") ? "" : " (estimated)");
        out.println(report == null ? Report.format(params, optics) : report);
        if (p.has("--params-out")) {
            File po = new File(p.required("--params-out"));
            TiffIO.checkNotInput(po, raw.file);
            ParametersJson.write(params, optics, po.toPath());
        }
        out.println(filters);
        ReconstructionPlan plan = ReconstructionPlan.create(ref.width(), ref.height(), optics, params, filters);
        long t1 = System.nanoTime();
        float[][] result = reconstructAll(plan, raw.frames, bg, threads);
        double ms = (System.nanoTime() - t1) / 1e6;
        TiffIO.writeFloat(output, result, plan.outputWidth(), plan.outputHeight(), optics.pixelNm() / 2, raw.file);
        out.printf(Locale.ROOT, "reconstructed %d frame(s) in %.0f ms (%.1f ms per frame, %d threads)%n", result.length, ms, ms / result.length, threads);
        out.println("wrote " + output + " (" + plan.outputWidth() + "x" + plan.outputHeight() + " px, " + result.length + " planes, 32-bit)");
    }

    /** Reconstructs every frame with one plan, frames in parallel. */
    static float[][] reconstructAll(ReconstructionPlan plan, List<SimFrame> frames, double background, int threads) {
        ExecutorService pool = pool(Math.min(threads, frames.size()));
        try {
            return reconstructAll(plan, frames, background, pool);
        } finally {
            pool.shutdownNow();
        }
    }

    /** Daemon threads, so a stuck worker never holds the JVM open after main returns. */
    static ExecutorService pool(int threads) {
        return Executors.newFixedThreadPool(threads, r -> {
            Thread t = new Thread(r, "lagsim-recon");
            t.setDaemon(true);
            return t;
        });
    }

    /**
     * Reconstructs every frame on the given pool; reusing one pool keeps each worker's FFT plans
     * (cached per thread) warm across calls.
     */
    static float[][] reconstructAll(ReconstructionPlan plan, List<SimFrame> frames, double background, ExecutorService pool) {
        try {
            List<Future<float[]>> futures = new ArrayList<>();
            for (SimFrame f : frames) futures.add(pool.submit(() -> plan.reconstruct(f, background)));
            float[][] out = new float[frames.size()][];
            for (int i = 0; i < out.length; i++) out[i] = futures.get(i).get();
            return out;
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("reconstruction interrupted", e);
        } catch (ExecutionException e) {
            Throwable c = e.getCause();
            if (c instanceof RuntimeException) throw (RuntimeException) c;
            if (c instanceof Error) throw (Error) c;
            throw new IllegalStateException(c);
        }
    }

    // ---------------------------------------------------------------- widefield, estimate, sectioning

    private static void widefield(Options.Parsed p, PrintStream out) throws CliException, IOException {
        File output = new File(p.required("--output"));
        Raw raw = readRaw(p);
        double bg = p.number("--background", 0);
        float[][] result = new float[raw.frames.size()][];
        for (int f = 0; f < result.length; f++) {
            float[] wf = Widefield.sum(raw.frames.get(f));
            float sub = (float) (bg * raw.frames.get(f).nPlanes());
            if (sub != 0) for (int i = 0; i < wf.length; i++) wf[i] -= sub;
            result[f] = wf;
        }
        TiffIO.writeFloat(output, result, raw.image.width(), raw.image.height(), raw.image.pixelNm(), raw.file);
        out.println("wrote " + output + " (" + result.length + " widefield frame(s), sum of 9 raw planes each)");
    }

    private static void estimate(Options.Parsed p, PrintStream out) throws CliException, IOException {
        Raw raw = readRaw(p);
        Optics optics = optics(p, raw.image);
        int ef = estimationFrame(p, raw);
        SimFrame ref = raw.frames.get(ef);
        double bg = p.has("--background") ? p.number("--background", 0) : Background.estimate(ref);
        long t0 = System.nanoTime();
        EstimationResult r = IlluminationEstimator.estimateDetailed(ref, optics, bg, estimationSettings(p));
        IlluminationParameters params = r.parameters();
        double ms = (System.nanoTime() - t0) / 1e6;
        out.println(optics);
        out.printf(Locale.ROOT, "frame %d, background %.2f ADU, estimated in %.0f ms%n", ef + 1, bg, ms);
        out.println(Report.format(r, optics, expectedGain(p, optics), expectedFrom(p)));
        if (p.has("--params-out")) {
            File po = new File(p.required("--params-out"));
            TiffIO.checkNotInput(po, raw.file);
            ParametersJson.write(params, optics, po.toPath());
            out.println("wrote " + po);
        }
    }

    private static void sectioning(Options.Parsed p, PrintStream out) throws CliException, IOException {
        File output = new File(p.required("--output"));
        Sectioning.Method method = Sectioning.Method.parse(p.string("--method", "square-law"));
        String a = p.string("--angle", "all");
        int angle;
        if (a.equalsIgnoreCase("all")) angle = -1;
        else {
            angle = p.integer("--angle", 0) - 1;
            if (angle < 0 || angle > 2) throw CliException.input("--angle " + a + " is outside 1..3: give an angle number or all");
        }
        Raw raw = readRaw(p);
        double bg = p.has("--background") ? p.number("--background", 0) : Background.estimate(raw.frames.get(estimationFrame(p, raw)));
        float[][] result = new float[raw.frames.size()][];
        for (int f = 0; f < result.length; f++) result[f] = Sectioning.reconstruct(raw.frames.get(f), bg, method, angle);
        TiffIO.writeFloat(output, result, raw.image.width(), raw.image.height(), raw.image.pixelNm(), raw.file);
        out.println("wrote " + output + " (" + result.length + " sectioned frame(s), " + method.key() + ")");
    }
}
