package org.lagsim.cli;

import org.lagsim.align.AlignmentJson;
import org.lagsim.align.ChannelAlignment;
import org.lagsim.estimate.EstimationResult;
import org.lagsim.estimate.IlluminationEstimator;
import org.lagsim.estimate.NoPatternFoundException;
import org.lagsim.estimate.OutOfFocusLight;
import org.lagsim.batch.Sectioning;
import org.lagsim.estimate.ParametersJson;
import org.lagsim.batch.Cancellation;
import org.lagsim.batch.FramePipeline;
import org.lagsim.batch.StackReconstruction;
import org.lagsim.io.TiffStackWriter;
import org.lagsim.ij.AlignmentImages;
import org.lagsim.layout.CameraLayout;
import org.lagsim.model.IlluminationParameters;
import org.lagsim.model.SimFrame;
import org.lagsim.optics.Optics;
import org.lagsim.recon.Background;
import org.lagsim.recon.FilterSettings;
import org.lagsim.recon.ReconstructionPlan;
import org.lagsim.recon.Widefield;

import java.io.File;
import java.io.IOException;
import java.io.PrintStream;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Queue;
import java.util.concurrent.ConcurrentLinkedQueue;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;

/**
 * The reconstruct command: estimate (or read) the parameters on one frame, reconstruct every frame;
 * with an Optosplit layout each camera part is a channel with its own emission and estimate.
 */
final class ReconstructCommand implements Command {
    @Override public String name() { return "reconstruct"; }

    @Override public String summary() { return "SIM reconstruction of every frame at 2x sampling"; }

    @Override
    public Options options() {
        return CommonOptions.layoutOptions(CommonOptions.filterOptions(CommonOptions.frameOptions(new Options("reconstruct",
                "SIM reconstruction of every frame (one parameter estimate per channel), 32-bit float output at 2x sampling.")
                .value("--input", "FILE", "raw TIFF, 9 planes per frame, phases fastest then angles (required)")
                .value("--output", "FILE", "output TIFF (required; never the input)")))
                .value("--sectioning", "CHOICE", "optical sectioning: auto (the default without --filter and --attenuation: on when the measured "
                        + "out-of-focus light is high), on (RL in + Wiener out with OTF attenuation) or off (the filters as given)")
                .value("--threads", "N", "frames reconstructed in parallel (default: all cores)")
                .value("--params-in", "FILE", "use these parameters (JSON) instead of estimating (one channel)")
                .value("--params-out", "FILE", "write the parameters used (JSON; one channel)")
                .value("--alignment", "FILE", "alignment.json (align measure) applied to the channels of the result")
                .flag("--keep-existing", "leave an existing --output alone instead of replacing it")
                .value("--fallback", "widefield", "when no illumination pattern is found, write the widefield image (raw size) to --output and exit 0 instead of 3"));
    }

    @Override
    public void run(Options.Parsed p, PrintStream out) throws CliException, IOException {
        File output = new File(p.required("--output"));
        FilterSettings filters = CommonOptions.filters(p);
        Sectioning sectioning = sectioning(p);
        int threads = p.integer("--threads", Runtime.getRuntime().availableProcessors());
        if (threads < 1) throw CliException.input("--threads " + threads + " must be at least 1");
        String fallback = p.string("--fallback", "none");
        if (!fallback.equals("none") && !fallback.equals("widefield"))
            throw CliException.input("--fallback " + fallback + " is not known: the only fallback is widefield");
        if (p.flag("--keep-existing") && output.exists()) {
            out.println("keep existing: " + output + " is already there, not made again (without --keep-existing it is replaced)");
            return;
        }
        try (RawInput raw = RawInput.read(p, out)) {
            reconstruct(p, out, raw, output, filters, sectioning, threads, fallback.equals("widefield"));
        }
    }

    /**
     * The sectioning choice: as given, else off when --filter or --attenuation chose the filters, else
     * auto. On and auto choose the scheme and attenuation themselves, so they refuse --filter/--attenuation.
     */
    static Sectioning sectioning(Options.Parsed p) throws CliException {
        boolean chose = p.has("--filter") || p.flag("--attenuation");
        if (!p.has("--sectioning")) return chose ? Sectioning.OFF : Sectioning.AUTO;
        Sectioning s;
        try {
            s = Sectioning.parse(p.string("--sectioning", "auto"));
        } catch (IllegalArgumentException e) {
            throw CliException.input("--sectioning: " + e.getMessage());
        }
        if (s != Sectioning.OFF && chose)
            throw CliException.input("--sectioning " + s.key() + " chooses the filter scheme and OTF attenuation itself: leave out --filter and "
                    + "--attenuation, or give --sectioning off to use them as given");
        return s;
    }

    private static void reconstruct(Options.Parsed p, PrintStream out, RawInput raw, File output, FilterSettings filters, Sectioning sectioning,
                                    int threads, boolean widefieldFallback) throws CliException, IOException {
        int ef = CommonOptions.estimationFrame(p, raw);
        SimFrame full = raw.frame(ef);
        CameraLayout layout = CommonOptions.cameraLayout(p);
        // The widefield image only serves to find an Optosplit's gap.
        CameraLayout.Parts parts = layout.cut(raw.width(), raw.height(), layout.findsGap() ? Widefield.sum(full) : null);
        int nC = parts.regions().size();
        List<Optics> optics = CommonOptions.optics(p, raw.pixelNm(), nC);
        if (nC > 1) {
            out.println("camera parts " + parts);
            if (p.has("--params-in") || p.has("--params-out"))
                throw CliException.input("--params-in and --params-out hold one channel's parameters; with --layout each channel is estimated "
                        + "on its own part (the report below lists them)");
        }
        out.println(filters);
        ReconstructionPlan[] plans = new ReconstructionPlan[nC];
        double[] bg = new double[nC];
        StringBuilder info = new StringBuilder("LAG SIM reconstruction (command line) of ").append(raw.file.getName()).append('\n');
        if (nC > 1) info.append(AlignmentImages.CAMERA_PARTS).append(parts).append('\n');
        StringBuilder channelInfo = new StringBuilder();
        try {
            for (int c = 0; c < nC; c++) {
                SimFrame ref = nC > 1 ? parts.cut(full, c) : full;
                if (nC > 1) out.printf(Locale.ROOT, "channel %d (%s):%n", c + 1, parts.region(c));
                bg[c] = background(p, ref);
                plans[c] = plan(p, out, ref, ef, optics.get(c), filters, sectioning, bg[c], channelInfo, nC > 1 ? c : -1);
            }
            // The Settings line, as the Fiji commands write it: align measure reads each channel's optics from it.
            info.append(AlignmentImages.SETTINGS);
            for (int c = 0; c < nC; c++) info.append("channel ").append(c + 1).append(": ").append(optics.get(c)).append(", ");
            info.append(plans[0].filters()).append('\n').append(channelInfo);
        } catch (NoPatternFoundException e) {
            if (!widefieldFallback) throw CliException.noPattern(e.getMessage() + "; or add --fallback widefield");
            writeWidefieldFallback(raw, background(p, full), output, e.getMessage(), out);
            return;
        }
        int ow = plans[0].outputWidth(), oh = plans[0].outputHeight();
        double pixelNm = optics.get(0).pixelNm() / 2;
        ChannelAlignment alignment = null;
        if (p.has("--alignment")) {
            String file = p.required("--alignment");
            alignment = AlignmentJson.read(new File(file).toPath()).forRegions(parts.regions());
            String warning = alignment.check(nC, ow, oh, pixelNm);
            if (warning != null) out.println("WARNING: " + warning);
            info.append(AlignmentImages.note(file, alignment));
            out.println(alignment.describe());
        }
        ChannelAlignment align = alignment;
        // Results already written take the next frames' results (every channel is ow x oh): a series then allocates
        // no 4 MB array per 512 px frame, which in a fresh process is also fresh memory the system must zero.
        Queue<float[]> written = new ConcurrentLinkedQueue<>();
        // The CPU clock is read before the wall clock starts: its first reading loads the management classes (about 30 ms
        // in a fresh process), which is no work on the frames.
        long cpu1 = Measure.processCpuNanos(), t1 = System.nanoTime();
        OutputFile.write(output, out, tmp -> {
            try (TiffStackWriter w = new TiffStackWriter(tmp, ow, oh, nC, 1, raw.frames, pixelNm, info.toString())) {
                FramePipeline.run(raw.frames, threads, new FramePipeline.Reader() {
                    /** The estimation frame, read and checked already: handed on once instead of read again. */
                    private SimFrame estimationFrame = full;

                    @Override public SimFrame read(int i) throws IOException { return read(i, null); }

                    @Override public SimFrame read(int i, SimFrame done) throws IOException {
                        if (i == ef && estimationFrame != null) {
                            SimFrame f = estimationFrame;
                            estimationFrame = null;
                            return f;
                        }
                        return raw.frame(i, done);
                    }
                }, (i, f) -> {
                    float[][] channels = new float[nC][];
                    for (int c = 0; c < nC; c++) {
                        float[] image = written.poll();
                        if (image == null) image = new float[ow * oh];
                        plans[c].reconstruct(nC > 1 ? parts.cut(f, c) : f, bg[c], image);
                        channels[c] = image;
                    }
                    if (align != null) align.apply(channels, ow, oh, pixelNm);
                    return channels;
                }, (i, channels) -> {
                    for (float[] image : channels) {
                        w.write(image);
                        written.offer(image);
                    }
                }, i -> "frame " + (i + 1), null, Cancellation.NEVER);
            }
        });
        double ms = (System.nanoTime() - t1) / 1e6, cpuMs = (Measure.processCpuNanos() - cpu1) / 1e6;
        for (String w : raw.warningSummary()) out.println("WARNING: " + w);
        out.printf(Locale.ROOT, "reconstructed %d frame(s) in %.0f ms (%.1f ms per frame, %d threads; %.1f ms CPU per frame), written as they finished%n",
                raw.frames, ms, ms / raw.frames, threads, cpuMs / raw.frames);
        out.println("wrote " + output + " (" + ow + "x" + oh + " px, " + nC + " channel(s) x " + raw.frames + " frame(s), 32-bit)");
    }

    private static double background(Options.Parsed p, SimFrame ref) throws CliException {
        return p.has("--background") ? p.number("--background", 0) : Background.estimate(ref);
    }

    /**
     * Estimates (or reads) one channel's parameters on its estimation frame, prints the report, and makes its plan.
     * @param channel 0-based channel named in a no-pattern message, negative for none
     * @throws NoPatternFoundException when an angle's pattern is not found (or the parameters read say so)
     */
    private static ReconstructionPlan plan(Options.Parsed p, PrintStream out, SimFrame ref, int ef, Optics optics, FilterSettings filters,
                                           Sectioning sectioning, double bg, StringBuilder info, int channel) throws CliException, IOException {
        long t0 = System.nanoTime();
        IlluminationParameters params;
        EstimationResult r = null;
        String report = null;
        if (p.has("--params-in")) {
            params = ParametersJson.read(new File(p.required("--params-in")).toPath());
            if (params.nAngles() != ref.nAngles())
                throw CliException.input(p.required("--params-in") + " has " + params.nAngles() + " angles, the data " + ref.nAngles());
            out.println("parameters from " + p.required("--params-in"));
        } else {
            r = IlluminationEstimator.estimateDetailed(ref, optics, bg, CommonOptions.estimationSettings(p));
            params = r.parameters();
            out.printf(Locale.ROOT, "estimated on frame %d in %.0f ms%n", ef + 1, (System.nanoTime() - t0) / 1e6);
            if (!r.allFound()) {
                report = Report.format(r, optics, CommonOptions.expectedGain(p, optics), CommonOptions.expectedFrom(p));
                out.println(optics);
                out.println(report);
                throw new NoPatternFoundException(r.noPatternMessage(channel), r);
            }
        }
        OutOfFocusLight oof = OutOfFocusLight.measure(ref, optics, bg, params);
        Sectioning.Decision decision = sectioning.decide(filters, oof, optics, params);
        report = r == null ? Report.format(null, params, optics, Double.NaN, "", oof)
                : Report.format(r, params, optics, CommonOptions.expectedGain(p, optics), CommonOptions.expectedFrom(p), oof);
        out.println(optics);
        out.printf(Locale.ROOT, "background %.2f ADU%s%n", bg, p.has("--background") ? "" : " (estimated)");
        out.println(report);
        out.println(decision.message);
        if (decision.filters != filters) out.println(decision.filters);
        info.append(optics).append('\n').append(String.format(Locale.ROOT, "background %.2f ADU, parameters estimated on frame %d%n", bg, ef + 1))
                .append(report).append('\n').append(decision.message).append('\n');
        for (String w : StackReconstruction.filterWarnings(Math.max(channel, 0), optics, params, decision.filters)) {
            out.println("WARNING: " + w);
            info.append("WARNING: ").append(w).append('\n');
        }
        if (p.has("--params-out")) OutputFile.writeParameters(new File(p.required("--params-out")), out, params, optics, r);
        return ReconstructionPlan.create(ref.width(), ref.height(), optics, params, decision.filters);
    }

    /** The widefield image of every frame where the SIM result would go, saying so in the report and in the file's Info. */
    private static void writeWidefieldFallback(RawInput raw, double bg, File output, String why, PrintStream out) throws IOException {
        String info = "LAG SIM widefield fallback (reconstruct --fallback widefield): " + why
                + "\nEach plane is the sum of the 9 raw planes of one SIM frame minus 9 x the background " + bg + " ADU; raw sampling, not SIM.";
        RawInput.Frames.write(raw, output, raw.width(), raw.height(), raw.pixelNm(), info, out, f -> WidefieldCommand.widefield(f, bg));
        out.println("warning: " + why);
        out.println("wrote the widefield fallback " + output + " (" + raw.width() + "x" + raw.height() + " px, " + raw.frames
                + " plane(s), sum of the 9 raw planes minus background; not a SIM reconstruction)");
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
}
