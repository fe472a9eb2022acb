package org.lagsim.cli;

import org.lagsim.batch.SafeOutput;
import org.lagsim.check.ChannelCheck;
import org.lagsim.check.CheckFiles;
import org.lagsim.check.FrameSeries;
import org.lagsim.check.IntensityProfile;
import org.lagsim.estimate.EstimationResult;
import org.lagsim.estimate.IlluminationEstimator;
import org.lagsim.estimate.ParametersJson;
import org.lagsim.ij.TiffIO;
import org.lagsim.layout.CameraLayout;
import org.lagsim.layout.RawLayout;
import org.lagsim.layout.RawOrder;
import org.lagsim.model.IlluminationParameters;
import org.lagsim.model.SimFrame;
import org.lagsim.optics.Optics;
import org.lagsim.recon.Background;
import org.lagsim.recon.ReconstructionPlan;
import org.lagsim.recon.Widefield;

import java.io.File;
import java.io.IOException;
import java.io.PrintStream;
import java.io.UncheckedIOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * The check command: SIM check of a raw stack (and optionally its result), written as JSON, PNGs,
 * a TIFF map and an HTML page; with an Optosplit layout each camera part is a channel.
 */
final class CheckCommand implements Command {
    @Override public String name() { return "check"; }

    @Override public String summary() { return "quality checks of raw data (and a result): check.json, pictures, check.html"; }

    @Override
    public Options options() {
        return CommonOptions.layoutOptions(CommonOptions.filterOptions(CommonOptions.frameOptions(new Options("check",
                "SIM check: intensity profile, motion, Fourier projections, MCNR map of the raw data, and with --recon the result's histogram, "
                        + "Fourier plot and modulation contrast map; a verdict with reasons. Writes DIR/check.json, one PNG per picture, "
                        + "DIR/mcnr_map_c1.tif and DIR/check.html. Give the filter options the result was made with (its resolution is "
                        + "measured against the noise those filters carry into it).")
                .value("--input", "FILE", "raw TIFF, 9 planes per frame, phases fastest then angles (required)")
                .value("--recon", "FILE", "the reconstructed result of this raw stack (32-bit TIFF at 2x sampling)")
                .value("--output", "DIR", "folder for the check files (required; created if missing)"))
                .value("--params-in", "FILE", "check with these parameters (JSON, as reconstruct --params-in) instead of estimating (one channel)")));
    }

    @Override
    public void run(Options.Parsed p, PrintStream out) throws CliException, IOException {
        try (RawInput raw = RawInput.read(p, out)) {
            check(p, out, new File(p.required("--output")).toPath(), raw);
        }
    }

    private static void check(Options.Parsed p, PrintStream out, Path dir, RawInput raw) throws CliException, IOException {
        int ef = CommonOptions.estimationFrame(p, raw);
        CameraLayout.Parts parts = CommonOptions.cameraLayout(p).cut(raw.width(), raw.height(), Widefield.sum(raw.frame(ef)));
        int nC = parts.regions().size();
        if (nC > 1 && p.has("--params-in"))
            throw CliException.input("--params-in holds one channel's parameters; with --layout each channel is estimated on its own part");
        List<Optics> optics = CommonOptions.optics(p, raw.pixelNm(), nC);
        TiffIO.Image r = null;
        File rf = null;
        if (p.has("--recon")) {
            rf = new File(p.required("--recon"));
            r = TiffIO.read(rf);
            int w = parts.width(), h = parts.height();
            if (r.width() != 2 * w || r.height() != 2 * h)
                throw CliException.input(rf + " is " + r.width() + "x" + r.height() + " px; the result of a " + w + "x" + h
                        + (nC > 1 ? " camera part" : " raw stack") + " is " + 2 * w + "x" + 2 * h + " px: give the result of this raw stack");
            if (r.nPlanes() != nC && r.nPlanes() != nC * raw.frames)
                throw CliException.input(rf + " has " + r.nPlanes() + " planes; the result of " + nC + " channel(s) x " + raw.frames
                        + " frame(s) has " + nC * raw.frames + " (or " + nC + " for the estimation frame alone): give the result of this raw stack");
        }
        if (nC > 1) out.println("camera parts " + parts);
        List<ChannelCheck> checks = new ArrayList<>();
        long t0 = System.nanoTime();
        for (int c = 0; c < nC; c++) {
            int part = c;
            // Frames are read from disk one at a time (and cut to this channel's part): memory does not grow with the series.
            IntensityProfile.Frames frames = (ch, z, t) -> {
                try {
                    SimFrame f = raw.frame(t);
                    return nC > 1 ? parts.cut(f, part) : f;
                } catch (IOException e) {
                    throw new UncheckedIOException(e);
                }
            };
            float[] recon = r == null ? null : r.planes()[r.nPlanes() == nC ? c : ef * nC + c];
            checks.add(check(p, c, frames, raw.frames, ef, optics.get(c), recon, out));
        }
        double ms = (System.nanoTime() - t0) / 1e6;
        List<Path> inputs = new ArrayList<>();
        inputs.add(raw.file.toPath());
        if (rf != null) inputs.add(rf.toPath());
        List<Path> files = CheckFiles.write(new SafeOutput(dir, inputs, true), "", checks, raw.file.getName(), true);
        out.printf(Locale.ROOT, "checks in %.0f ms%n", ms);
        out.println("wrote " + files.size() + " files to " + dir + " (open " + dir.resolve("check.html") + ")");
    }

    /** Estimates (or reads) the pattern of one channel on its estimation frame and runs every check, printing the summary. */
    private static ChannelCheck check(Options.Parsed p, int c, IntensityProfile.Frames frames, int nFrames, int ef, Optics optics, float[] recon,
                                      PrintStream out) throws CliException, IOException {
        SimFrame ref = frames.frame(c, 0, ef);
        double bg = p.has("--background") ? p.number("--background", 0) : Background.estimate(ref);
        IlluminationParameters params = null;
        String problem = null;
        if (p.has("--params-in")) {
            params = ParametersJson.read(new File(p.required("--params-in")).toPath());
            if (params.nAngles() != ref.nAngles())
                throw CliException.input(p.required("--params-in") + " has " + params.nAngles() + " angles, the data " + ref.nAngles());
        } else {
            try {
                EstimationResult r = IlluminationEstimator.estimateDetailed(ref, optics, bg, CommonOptions.estimationSettings(p));
                // A pattern not found in some angle: the estimator's reason (which angles, why) is the check's.
                if (r.allFound()) params = r.parameters();
                else problem = r.noPatternMessage();
            } catch (IllegalArgumentException e) {
                problem = e.getMessage();
            }
        }
        // The stack's SIM frames as time points of one channel.
        RawLayout layout = RawLayout.of(1, 1, 9 * nFrames, RawOrder.PHASES_FASTEST);
        IntensityProfile profile = IntensityProfile.measure(layout, 0, frames, bg);
        ChannelCheck.Result result = recon == null ? null : new ChannelCheck.Result(recon, 2 * ref.width(), 2 * ref.height(),
                params == null ? null : ReconstructionPlan.create(ref.width(), ref.height(), optics, params, CommonOptions.filters(p)));
        ChannelCheck check = ChannelCheck.run(c + 1, ref, optics, bg, params, problem, profile, result);
        check = check.atFrame(0, ef, nFrames > 1 ? FrameSeries.measure(frames, c, 1, nFrames, optics, bg, params, check) : null);
        out.printf(Locale.ROOT, "channel %d: %s%nframe %d, background %.2f ADU%s%n", c + 1, optics, ef + 1, bg, p.has("--background") ? "" : " (estimated)");
        out.println(check.noise());
        out.println("intensity: " + check.intensity());
        out.println("motion: " + check.motion());
        out.printf(Locale.ROOT, "MCNR: feature mean %.2f%n", check.mcnr().featureMean());
        if (check.series() != null) out.println("every frame: " + check.series());
        if (check.recon() != null) out.println("result: " + check.recon());
        out.println("verdict: " + check.verdict().level().label());
        for (String reason : check.verdict().reasons()) out.println("  - " + reason);
        for (String line : check.verdict().information()) out.println("  information: " + line);
        return check;
    }
}
