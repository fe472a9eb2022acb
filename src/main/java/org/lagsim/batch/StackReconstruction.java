package org.lagsim.batch;

import org.lagsim.estimate.EstimationResult;
import org.lagsim.estimate.IlluminationEstimator;
import org.lagsim.estimate.NoPatternFoundException;
import org.lagsim.estimate.OutOfFocusLight;
import org.lagsim.estimate.QualityReport;
import org.lagsim.layout.RawLayout;
import org.lagsim.layout.Sharpness;
import org.lagsim.model.FrameCheck;
import org.lagsim.model.IlluminationParameters;
import org.lagsim.model.SimFrame;
import org.lagsim.optics.Lens;
import org.lagsim.optics.Optics;
import org.lagsim.optics.ResolutionTable;
import org.lagsim.recon.Background;
import org.lagsim.recon.FilterSettings;
import org.lagsim.recon.ReconstructionPlan;
import org.lagsim.recon.Widefield;

import java.io.IOException;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Locale;
import java.util.function.IntFunction;

/**
 * Reconstructs every SIM frame of a (channels x z x t) acquisition: per channel the pattern is
 * estimated once, on the most in-focus slice of a z-stack or the first frame of a time series
 * (thesis 2.5.2), checked (QualityReport), and one plan reconstructs all of that channel's frames
 * in parallel with progress, ETA and cancellation between frames. A channel without an illumination
 * pattern stops the run with a NoPatternFoundException before anything is reconstructed. Every
 * frame's data are checked before it is reconstructed (FrameCheck): a bad frame stops the run with
 * a message naming it.
 * Results stream to a FrameSink in order as they finish (FramePipeline), so a long time series
 * can go to disk without ever being held in memory; run without a sink collects them.
 */
public final class StackReconstruction {
    /** Access to the raw SIM frames, by 0-based channel, slice and frame. */
    public interface FrameSource {
        SimFrame frame(int c, int z, int t);

        /**
         * As {@link #frame(int, int, int)}, into the planes of a frame of this source whose work is
         * done (null when there is none), so that a long series need not allocate new planes per
         * frame; by default a new frame. Only frames that own their planes can be reused this way.
         */
        default SimFrame frame(int c, int z, int t, SimFrame reuse) { return frame(c, z, t); }

        /** The camera's maximum value (for saturation warnings), NaN when unknown (float data). */
        default double saturation() { return Double.NaN; }
    }

    /** Receives the reconstructed images in result order (c fastest, then z, then t), on one thread. */
    public interface FrameSink {
        /** Called once after estimation, before the first image: the result size and the estimates (for headers). */
        default void begin(Summary estimated) throws IOException {}

        void accept(int c, int z, int t, float[] image) throws IOException;
    }

    /** Decides, after estimation, whether to go on (the GUI asks the user on low modulation). */
    public interface QualityGate {
        QualityGate ALWAYS = r -> true;

        boolean proceed(QualityReport report);
    }

    /** The per-channel estimate and checks. */
    public static final class ChannelEstimate {
        public final int channel, slice, frame;
        public final double background;
        public final IlluminationParameters parameters;
        public final FilterSettings filters;
        public final QualityReport report;
        /** The optical-sectioning line ("out-of-focus light 62 %: optical sectioning on (...)"). */
        public final String sectioning;
        private final Optics optics;
        private final List<String> filterWarnings;

        ChannelEstimate(int channel, int slice, int frame, double background, IlluminationParameters parameters,
                        FilterSettings filters, QualityReport report, String sectioning, Optics optics) {
            this.sectioning = sectioning;
            this.channel = channel;
            this.slice = slice;
            this.frame = frame;
            this.background = background;
            this.parameters = parameters;
            this.filters = filters;
            this.report = report;
            this.optics = optics;
            this.filterWarnings = filterWarnings(channel, optics, parameters, filters);
        }

        /** The same estimate with other filter settings (the Parameter chooser tests filters on one estimate). */
        public ChannelEstimate withFilters(FilterSettings f) {
            return new ChannelEstimate(channel, slice, frame, background, parameters, f, report, sectioning, optics);
        }

        /** The pattern's warnings (QualityReport), then those of the filter settings with this pattern (OTF attenuation). */
        public List<String> warnings() {
            List<String> w = new ArrayList<>(report.warnings());
            w.addAll(filterWarnings);
            return w;
        }

        /** Lines for the log and the result's metadata. */
        public String text() {
            StringBuilder s = new StringBuilder(String.format(Locale.ROOT, "Channel %d: pattern estimated on slice %d, frame %d; background %.1f ADU; %s%n%s%n%s%s",
                    channel + 1, slice + 1, frame + 1, background, filters, parameters, report.text(),
                    sectioning == null ? "" : "  " + sectioning + "\n"));
            for (String w : filterWarnings) s.append("  WARNING: ").append(w).append('\n');
            return s.toString();
        }
    }

    /** Warnings about filter settings that do not suit the pattern (OTF attenuation without overlap), each naming the channel. */
    public static List<String> filterWarnings(int channel, Optics optics, IlluminationParameters parameters, FilterSettings filters) {
        String w = ReconstructionPlan.attenuationWarning(optics, parameters, filters);
        return w == null ? Collections.<String>emptyList()
                : Collections.singletonList(String.format(Locale.ROOT, "channel %d: %s", channel + 1, w));
    }

    /** What a run did: the result size, the per-channel estimates and every warning. */
    public static class Summary {
        public final int width, height;
        public final List<ChannelEstimate> estimates;
        private final List<String> dataWarnings;

        Summary(int width, int height, List<ChannelEstimate> estimates, List<String> dataWarnings) {
            this.width = width;
            this.height = height;
            this.estimates = Collections.unmodifiableList(estimates);
            this.dataWarnings = Collections.unmodifiableList(dataWarnings);
        }

        /** The estimates' warnings, then the data warnings (negative values, saturation) with their frame counts. */
        public List<String> warnings() {
            List<String> w = new ArrayList<>();
            for (ChannelEstimate e : estimates) w.addAll(e.warnings());
            w.addAll(dataWarnings);
            return w;
        }
    }

    /** A run kept in memory: the reconstructed frames in result order (c fastest, then z, then t). */
    public static final class Result extends Summary {
        public final float[][] frames;

        Result(Summary s, float[][] frames) {
            super(s.width, s.height, s.estimates, s.dataWarnings);
            this.frames = frames;
        }
    }

    private StackReconstruction() {}

    /** Estimates the pattern of channel c on the frame the request names (or the automatic choice). */
    public static ChannelEstimate estimate(RawLayout layout, FrameSource source, ReconstructionRequest req, int c) {
        int t = req.estimationFrame() > 0 ? req.estimationFrame() - 1 : 0;
        int z = req.estimationSlice() > 0 ? req.estimationSlice() - 1 : -1;
        if (t >= layout.frames()) throw new IllegalArgumentException("estimation frame " + (t + 1) + " is beyond the " + layout.frames() + " frame(s) of the data");
        if (z >= layout.slices()) throw new IllegalArgumentException("estimation slice " + (z + 1) + " is beyond the " + layout.slices() + " slice(s) of the data");
        if (z < 0) z = sharpestSlice(layout, source, c, t);
        SimFrame f = checkedFrame(layout, source, c, z, t, null);
        double bg = req.estimateBackground() ? Background.estimate(f) : req.background();
        Optics o = req.optics(c);
        EstimationResult r = IlluminationEstimator.estimateDetailed(f, o, bg, req.estimationSettings(c));
        IlluminationParameters p = r.parameters();
        FilterSettings fs = req.adaptiveWiener() ? AdaptiveDefaults.adapt(req.filters(), f, bg, o, p) : req.filters();
        OutOfFocusLight oof = r.allFound() ? OutOfFocusLight.measure(f, o, bg, p) : null;
        Sectioning.Decision d = req.sectioning().decide(fs, oof);
        double expected = req.lens() == Lens.CUSTOM ? Double.NaN : ResolutionTable.expectedGain(req.lens(), o.emissionNm(), req.mode());
        String from = req.lens().label() + " lens in " + req.mode().label() + " mode";
        return new ChannelEstimate(c, z, t, bg, p, d.filters, new QualityReport(c, o, expected, from, p, r, oof), d.message, o);
    }

    /** The slice whose widefield image is sharpest (Sharpness), at frame t. */
    public static int sharpestSlice(RawLayout layout, FrameSource source, int c, int t) {
        if (layout.slices() == 1) return 0;
        float[][] wf = new float[layout.slices()][];
        int w = 0, h = 0;
        for (int z = 0; z < wf.length; z++) {
            SimFrame f = source.frame(c, z, t);
            w = f.width();
            h = f.height();
            wf[z] = Widefield.sum(f);
        }
        return Sharpness.sharpest(wf, w, h);
    }

    /** Reads frame (c, z, t) and checks its data, naming it in any error; warnings go to the collector when given. */
    public static SimFrame checkedFrame(RawLayout layout, FrameSource source, int c, int z, int t, DataWarnings warnings) {
        return checkedFrame(layout, source, c, z, t, warnings, null);
    }

    /** As above, into the planes of a frame whose work is done (see {@link FrameSource#frame(int, int, int, SimFrame)}). */
    static SimFrame checkedFrame(RawLayout layout, FrameSource source, int c, int z, int t, DataWarnings warnings, SimFrame reuse) {
        SimFrame f = source.frame(c, z, t, reuse);
        int[] stackPlanes = new int[layout.planesPerFrame()];
        for (int k = 0; k < stackPlanes.length; k++) stackPlanes[k] = layout.stackIndex(c, z, t, k / layout.nPhases(), k % layout.nPhases());
        List<FrameCheck.Warning> w = FrameCheck.check(f, new FrameCheck.Position(c, z, t, stackPlanes), source.saturation());
        if (warnings != null) warnings.add(layout.resultIndex(c, z, t), w);
        return f;
    }

    /** Reconstructs every frame into memory; for results that fit (the Fiji commands show them). */
    public static Result run(RawLayout layout, FrameSource source, ReconstructionRequest req, QualityGate gate,
                             ProgressListener listener, Cancellation cancel) {
        float[][] out = new float[layout.simFrameCount()][];
        try {
            Summary s = run(layout, source, req, gate, (c, z, t, image) -> out[layout.resultIndex(c, z, t)] = image, listener, cancel);
            return new Result(s, out);
        } catch (IOException e) {
            throw new IllegalStateException("an in-memory sink cannot fail", e);
        }
    }

    /**
     * Reconstructs every frame and hands each result to the sink, in order, as soon as it and
     * all before it are done; nothing keeps the frames.
     * @throws IOException when the sink fails (disk full, folder gone)
     */
    public static Summary run(RawLayout layout, FrameSource source, ReconstructionRequest req, QualityGate gate, FrameSink sink,
                              ProgressListener listener, Cancellation cancel) throws IOException {
        int nC = layout.channels(), nZ = layout.slices();
        List<ChannelEstimate> estimates = new ArrayList<>();
        List<ReconstructionPlan> plans = new ArrayList<>();
        int w = 0, h = 0;
        for (int c = 0; c < nC; c++) {
            cancel.check();
            listener.progress(0, Double.NaN, "estimating the pattern of channel " + (c + 1));
            ChannelEstimate e = estimate(layout, source, req, c);
            listener.log(e.text());
            if (!e.report.patternFound()) throw new NoPatternFoundException(e.report.noPatternMessage(), e.report.estimate());
            if (!gate.proceed(e.report)) throw new Cancellation.CancelledException();
            estimates.add(e);
            SimFrame f = source.frame(c, e.slice, e.frame);
            w = f.width();
            h = f.height();
            plans.add(ReconstructionPlan.create(w, h, req.optics(c), e.parameters, e.filters));
        }
        sink.begin(new Summary(2 * w, 2 * h, estimates, Collections.<String>emptyList()));
        int total = layout.simFrameCount();
        DataWarnings warnings = new DataWarnings(listener, "LAG SIM: ");
        IntFunction<String> where = i -> String.format(Locale.ROOT, "channel %d, slice %d, frame %d", i % nC + 1, (i / nC) % nZ + 1, i / (nC * nZ) + 1);
        FramePipeline.run(total, req.threads(), new FramePipeline.Reader() {
                    @Override public SimFrame read(int i) { return read(i, null); }

                    @Override public SimFrame read(int i, SimFrame done) {
                        return checkedFrame(layout, source, i % nC, (i / nC) % nZ, i / (nC * nZ), warnings, done);
                    }
                },
                (i, f) -> plans.get(i % nC).reconstruct(f, estimates.get(i % nC).background),
                (i, image) -> sink.accept(i % nC, (i / nC) % nZ, i / (nC * nZ), image),
                where, ProgressTracker.of(listener, total), cancel);
        return new Summary(2 * w, 2 * h, estimates, warnings.summary());
    }
}
