package org.lagsim.cli;

import org.lagsim.check.ChannelCheck;
import org.lagsim.check.IntensityProfile;
import org.lagsim.estimate.EstimationSettings;
import org.lagsim.estimate.IlluminationEstimator;
import org.lagsim.estimate.ParametersJson;
import org.lagsim.ij.TiffIO;
import org.lagsim.layout.RawLayout;
import org.lagsim.layout.RawOrder;
import org.lagsim.model.IlluminationParameters;
import org.lagsim.model.SimFrame;
import org.lagsim.optics.Optics;
import org.lagsim.recon.FilterScheme;
import org.lagsim.recon.FilterSettings;
import org.lagsim.recon.ReconstructionPlan;
import org.lagsim.simulate.SimulatedStack;
import org.lagsim.simulate.SimulationSettings;
import org.lagsim.simulate.Simulator;

import java.io.File;
import java.io.IOException;
import java.io.PrintStream;
import java.nio.file.Files;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.ExecutorService;

/**
 * Times estimation and per-frame reconstruction on simulated time series at several field sizes,
 * filter schemes and thread counts, after warm-up runs, as medians in ms and in units of one
 * complex 1024 x 1024 FFT on one thread measured in the same run; also the memory a plan holds and
 * a frame allocates, fresh command-line processes (JIT cold), the Fiji commands' path and the
 * Parameter chooser's repeated test, and a summary against the speed targets. A measuring tool,
 * not a test: numbers depend on the machine and its load.
 */
final class Benchmark implements Command {
    @Override public String name() { return "benchmark"; }

    @Override public String summary() { return "timings of estimation and reconstruction on simulated series"; }

    Benchmark() {}

    @Override
    public Options options() {
        return CommonOptions.filterOptions(new Options("benchmark", "Median (min, max) times of estimation and reconstruction per frame on simulated series.")
                .value("--sizes", "LIST", "field sizes in px (default 256,512,1024)")
                .value("--threads", "LIST", "thread counts (default 1,2)")
                .value("--frames", "N", "frames per series (default 8)")
                .value("--reps", "N", "timed repetitions (default 5)")
                .value("--warmup", "N", "untimed warm-up runs (default 2)")
                .value("--schemes", "LIST", "filter schemes timed at --scheme-size: wiener, rl, rl-wiener, rl-rl, attenuation (default all)")
                .value("--scheme-size", "PX", "field size of the scheme comparison (default 512; 0 skips it)")
                .value("--fresh-reps", "N", "runs of each fresh-process measurement at 512 px (default 5; 0 skips them)")
                .flag("--no-plugin-path", "skip the Fiji-path and Parameter chooser timings")
                .value("--preset", "NAME", "simulation preset (default tirf100x)")
                .value("--stream", "N", "also stream an N-frame series through the reconstruct command (raw TIFF on disk in, result TIFF out) "
                        + "and compare its rate with in-memory reconstruction; run with e.g. -Xmx1g to show the memory stays flat")
                .value("--work", "DIR", "folder for the --stream files (default: the system's temporary folder; needs about 9 MB per 512 px frame)"));
    }

    /** The speed targets: measure -> largest ratio allowed (units unless the label says otherwise). */
    private final Map<String, double[]> summary = new LinkedHashMap<>();
    private double unitMs;

    @Override
    public void run(Options.Parsed p, PrintStream out) throws CliException, IOException {
        int[] sizes = p.integers("--sizes", new int[] {256, 512, 1024});
        int[] threads = p.integers("--threads", new int[] {1, 2});
        int frames = p.integer("--frames", 8), reps = p.integer("--reps", 5), warmup = p.integer("--warmup", 2);
        int schemeSize = p.integer("--scheme-size", 512), freshReps = p.integer("--fresh-reps", 5);
        if (frames < 2 || reps < 1 || warmup < 0 || freshReps < 0)
            throw CliException.input("--frames must be at least 2, --reps at least 1, --warmup and --fresh-reps at least 0");
        for (int t : threads) if (t < 1) throw CliException.input("thread counts must be at least 1, got " + t);
        for (int s : sizes) if (s < 64) throw CliException.input("sizes must be at least 64 px, got " + s);
        int stream = p.integer("--stream", 0);
        if (stream < 0) throw CliException.input("--stream must be a frame count, got " + stream);
        FilterSettings filters = CommonOptions.filters(p);
        List<String> schemes = Arrays.asList(p.string("--schemes", "wiener,rl,rl-wiener,rl-rl,attenuation").split(","));
        String preset = p.string("--preset", "tirf100x");
        out.printf(Locale.ROOT, "LAG SIM benchmark: Java %s, %d cores, max heap %d MB%n", System.getProperty("java.version"),
                Runtime.getRuntime().availableProcessors(), Runtime.getRuntime().maxMemory() >> 20);
        out.printf(Locale.ROOT, "preset %s, %d frames per series, %d repetitions after %d warm-up runs; %s%n", preset, frames, reps, warmup, filters);
        out.println(Measure.load("start"));
        Measure.Times unit = Measure.fftUnit(Math.max(reps, 9));
        unitMs = unit.median();
        out.println(line("FFT unit: complex 1024^2 forward, 1 thread", 1024, unit));
        int[] allSizes = sizes;
        if (schemeSize > 0 && Arrays.stream(sizes).noneMatch(s -> s == schemeSize)) {
            allSizes = Arrays.copyOf(sizes, sizes.length + 1);
            allSizes[sizes.length] = schemeSize;
        }
        for (int size : allSizes) {
            boolean listed = Arrays.stream(sizes).anyMatch(s -> s == size);
            long t0 = System.nanoTime();
            SimulatedStack stack = Simulator.simulate(SimulationSettings.preset(preset).size(size).frames(frames).seed(size).build());
            out.printf(Locale.ROOT, "%n%d x %d px: simulated %d frames in %.2f s%n", size, size, frames, (System.nanoTime() - t0) / 1e9);
            Optics optics = stack.optics();
            SimFrame first = stack.frame(0);
            double bg = stack.cameraOffset();
            IlluminationParameters[] est = new IlluminationParameters[1];
            Measure.Times te = Measure.time(warmup, reps, () -> est[0] = IlluminationEstimator.estimate(first, optics, bg, EstimationSettings.DEFAULT));
            out.println(line("estimation", size, te));
            if (size == 512) target("estimation, 512 px", te.median() / unitMs, 10, "units");
            List<SimFrame> series = new ArrayList<>();
            for (int t = 0; t < frames; t++) series.add(stack.frame(t));
            if (listed) schemeTimings(out, "Wiener out", size, optics, est[0], filters, series, bg, threads, warmup, reps, true);
            if (size == schemeSize)
                for (String s : schemes) {
                    FilterSettings f = schemeSettings(s.trim(), filters);
                    if (f.equals(filters) && listed) continue;
                    schemeTimings(out, label(f), size, optics, est[0], f, series, bg, threads, warmup, reps, false);
                }
            if (listed) checkTimings(out, size, optics, est[0], filters, first, bg, warmup, reps);
            if (listed && stream > 0) streamed(out, p, stack, est[0], filters, series, threads[threads.length - 1], frames, reps);
            if (size == 512 && freshReps > 0) freshProcesses(out, stack, est[0], freshReps);
            if (size == 512 && !p.flag("--no-plugin-path")) PluginPath.measure(out, this, stack, filters, warmup, reps);
        }
        out.println();
        out.println(Measure.load("end"));
        Measure.Times unitEnd = Measure.fftUnit(Math.max(reps, 9));
        out.println(line("FFT unit again at the end", 1024, unitEnd));
        out.println();
        out.printf(Locale.ROOT, "summary against the targets (unit %.2f ms):%n", unitMs);
        for (Map.Entry<String, double[]> e : summary.entrySet()) {
            double[] v = e.getValue();
            String unitName = v[2] == 0 ? "units" : v[2] == 1 ? "x" : v[2] == 2 ? "ms" : "MB";
            out.printf(Locale.ROOT, "  %-58s %8.2f %-5s (target <= %.1f)  %s%n", e.getKey(), v[0], unitName, v[1], v[0] <= v[1] ? "met" : "MISSED");
        }
    }

    /** Records one summary entry; kind is "units", "x" (a ratio of times), "ms" or "MB". */
    void target(String what, double value, double limit, String kind) {
        double k = kind.equals("units") ? 0 : kind.equals("x") ? 1 : kind.equals("ms") ? 2 : 3;
        summary.put(what, new double[] {value, limit, k});
    }

    double unitMs() { return unitMs; }

    private static FilterSettings schemeSettings(String name, FilterSettings base) throws CliException {
        FilterSettings.Builder b = base.toBuilder().attenuation(false);
        if (name.equals("attenuation")) return b.scheme(FilterScheme.WIENER).attenuation(true).build();
        try {
            return b.scheme(FilterScheme.parse(name)).build();
        } catch (IllegalArgumentException e) {
            throw CliException.input("--schemes: " + e.getMessage());
        }
    }

    private static String label(FilterSettings f) {
        return f.scheme().label() + (f.attenuation() ? " + attenuation" : "");
    }

    private void schemeTimings(PrintStream out, String what, int size, Optics optics, IlluminationParameters params, FilterSettings filters,
                               List<SimFrame> series, double bg, int[] threads, int warmup, int reps, boolean withPlanAndMemory) {
        if (withPlanAndMemory) {
            Measure.Times tp = Measure.time(warmup, reps, () -> ReconstructionPlan.create(size, size, optics, params, filters));
            out.println(line("plan", size, tp));
        }
        // As a time series written frame by frame: one output array, reused.
        float[] result = new float[4 * size * size];
        long heap0 = Measure.usedHeapAfterGc();
        ReconstructionPlan plan = ReconstructionPlan.create(size, size, optics, params, filters);
        for (int i = 0; i < Math.max(warmup, 1); i++) plan.reconstruct(series.get(i % series.size()), bg, result);
        long heap1 = Measure.usedHeapAfterGc();
        long alloc0 = Measure.allocatedByThisThread();
        for (SimFrame f : series) plan.reconstruct(f, bg, result);
        long alloc1 = Measure.allocatedByThisThread();
        double perFrameMb = (alloc1 - alloc0) / 1048576.0 / series.size();
        out.printf(Locale.ROOT, "  %-46s %4d px: plan holds %.1f MB (with one thread's work buffers); a warm frame allocates %s (into a reused %.1f MB result array)%n",
                "memory, " + what, size, (heap1 - heap0) / 1048576.0,
                alloc0 < 0 ? "(unknown on this JVM)" : String.format(Locale.ROOT, "%.2f MB", perFrameMb), 4.0 * result.length / 1048576);
        if (withPlanAndMemory && size == 512 && alloc0 >= 0)
            target("allocation per warm 512 px frame of a series (MB)", perFrameMb, 2, "MB");
        double[] medians = new double[threads.length];
        for (int k = 0; k < threads.length; k++) {
            int nt = threads[k];
            // One pool for warm-up and timed runs, as in a long time series.
            ExecutorService pool = ReconstructCommand.pool(nt);
            Measure.Times tr;
            try {
                tr = Measure.time(warmup, reps, () -> ReconstructCommand.reconstructAll(plan, series, bg, pool)).scaled(1.0 / series.size());
            } finally {
                pool.shutdownNow();
            }
            medians[k] = tr.median();
            out.println(line(what + " per frame, " + nt + " thread" + (nt == 1 ? "" : "s"), size, tr));
            if (nt == 2 && (size == 512 || size == 1024) && !filters.attenuation()) {
                double limit = filters.scheme() == FilterScheme.WIENER ? (size == 512 ? 1 : 4)
                        : filters.scheme() == FilterScheme.RL_RL ? Double.NaN : 3;
                if (!Double.isNaN(limit) && (size == 512 || filters.scheme() == FilterScheme.WIENER))
                    target(what + ", " + size + " px frame, 2 threads", tr.median() / unitMs, limit, "units");
            }
        }
        for (int k = 1; k < threads.length; k++)
            out.printf(Locale.ROOT, "  %-46s %4d px: %d threads vs %d: %.2fx faster per frame%n", what + " speed-up", size, threads[k], threads[0],
                    medians[0] / medians[k]);
    }

    /** The SIM check of one frame: the raw checks, and with the plan's own result (a batch's check, its noise floor included). */
    private void checkTimings(PrintStream out, int size, Optics optics, IlluminationParameters params, FilterSettings filters, SimFrame frame,
                              double bg, int warmup, int reps) {
        RawLayout one = RawLayout.of(1, 9, 1, RawOrder.PHASES_FASTEST);
        ReconstructionPlan plan = ReconstructionPlan.create(size, size, optics, params, filters);
        out.println(line("SIM check, raw", size, Measure.time(warmup, reps, () -> ChannelCheck.run(1, frame, optics, bg, params, null,
                IntensityProfile.measure(one, 0, (c, z, t) -> frame, bg), null))));
        out.println(line("SIM check, raw and result", size, Measure.time(warmup, reps, () -> ChannelCheck.run(1, frame, optics, bg, params, null,
                IntensityProfile.measure(one, 0, (c, z, t) -> frame, bg), ChannelCheck.Result.ofPlan(plan, frame, bg)))));
    }

    /** The streamed series of StreamBenchmark against in-memory reconstruction of the same series. */
    private static void streamed(PrintStream out, Options.Parsed p, SimulatedStack stack, IlluminationParameters params, FilterSettings filters,
                                 List<SimFrame> series, int threads, int frames, int reps) throws CliException, IOException {
        ReconstructionPlan plan = ReconstructionPlan.create(stack.width(), stack.height(), stack.optics(), params, filters);
        ExecutorService pool = ReconstructCommand.pool(threads);
        try {
            StreamBenchmark.run(out, stack, p.integer("--stream", 0), threads, filters, java.nio.file.Paths.get(p.string("--work", System.getProperty("java.io.tmpdir"))),
                    () -> ReconstructCommand.reconstructAll(plan, series, stack.cameraOffset(), pool), frames, reps);
        } finally {
            pool.shutdownNow();
        }
    }

    /**
     * A 20-frame series and its first frame as TIFFs, reconstructed and estimated by new command-line
     * processes: per frame over the whole series, and estimation as a whole estimate run minus a
     * widefield run on the same file (both read the file and start the JVM).
     */
    private void freshProcesses(PrintStream out, SimulatedStack stack512, IlluminationParameters params, int reps) throws CliException, IOException {
        int n = 20;
        File dir = Files.createTempDirectory("lagsim-benchmark").toFile();
        try {
            SimulatedStack s = Simulator.simulate(stack512.settings().toBuilder().frames(n).build());
            Optics o = s.optics();
            File raw = new File(dir, "raw.tif"), one = new File(dir, "one.tif"), paramsFile = new File(dir, "params.json");
            TiffIO.writeFloat(raw, s.rawPlanes(), s.width(), s.height(), o.pixelNm());
            TiffIO.writeFloat(one, s.framePlanes(0), s.width(), s.height(), o.pixelNm());
            ParametersJson.write(params, o, paramsFile.toPath());
            String na = String.valueOf(o.na()), em = String.valueOf(o.emissionNm()), bg = String.valueOf(s.cameraOffset());
            String[] recon = {"reconstruct", "--input", raw.getPath(), "--output", new File(dir, "out.tif").getPath(),
                    "--na", na, "--emission", em, "--background", bg, "--params-in", paramsFile.getPath(), "--threads", "2"};
            String[] estimate = {"estimate", "--input", one.getPath(), "--na", na, "--emission", em, "--background", bg};
            String[] widefield = {"widefield", "--input", one.getPath(), "--output", new File(dir, "wf.tif").getPath()};
            double warmFrame = warm("Wiener out per frame, 2 threads"), warmEst = warm("estimation");
            for (boolean quick : new boolean[] {false, true}) {
                List<String> jvm = quick ? FreshProcesses.QUICK_START : Arrays.asList();
                String how = quick ? "fresh process (quick start): " : "fresh process: ";
                double[] perFrame = new double[reps], wall = new double[reps], est = new double[reps], wf = new double[reps], diff = new double[reps];
                for (int i = 0; i < reps; i++) {
                    FreshProcesses.Run r = FreshProcesses.run(jvm, recon);
                    perFrame[i] = r.perFrameMs();
                    wall[i] = r.wallMs;
                    est[i] = FreshProcesses.run(jvm, estimate).wallMs;
                    wf[i] = FreshProcesses.run(jvm, widefield).wallMs;
                    diff[i] = est[i] - wf[i];
                }
                Measure.Times pf = new Measure.Times(perFrame), td = new Measure.Times(diff);
                out.println(line(how + n + "-frame series, per frame, 2 thr", 512, pf));
                out.println(line(how + n + "-frame series, whole run", 512, new Measure.Times(wall)));
                out.println(line(how + "estimate run", 512, new Measure.Times(est)));
                out.println(line(how + "widefield run", 512, new Measure.Times(wf)));
                out.println(line(how + "estimation (estimate - widefield)", 512, td));
                String which = quick ? " (quick start)" : "";
                if (!Double.isNaN(warmFrame))
                    target("fresh process" + which + " vs warm, Wiener out per 512 px frame (x)", pf.median() / warmFrame, 1.5, "x");
                if (!Double.isNaN(warmEst)) target("fresh process" + which + " vs warm, estimation 512 px (x)", td.median() / warmEst, 2, "x");
            }
        } finally {
            File[] files = dir.listFiles();
            if (files != null) for (File f : files) Files.deleteIfExists(f.toPath());
            Files.deleteIfExists(dir.toPath());
        }
    }

    /** Medians of this run's 512 px lines, by label, for the fresh-process ratios. */
    private final Map<String, Double> warm512 = new LinkedHashMap<>();

    double warm(String what) {
        Double v = warm512.get(what);
        return v == null ? Double.NaN : v;
    }

    String line(String what, int size, Measure.Times t) {
        if (size == 512) warm512.put(what, t.median());
        return String.format(Locale.ROOT, "  %-46s %4d px: median %8.1f ms = %6.2f units (min %.1f, max %.1f, %d runs)",
                what, size, t.median(), t.median() / unitMs, t.min(), t.max(), t.runs());
    }
}
