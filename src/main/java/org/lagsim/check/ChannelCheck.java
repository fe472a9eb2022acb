package org.lagsim.check;

import org.lagsim.estimate.OutOfFocusLight;
import org.lagsim.model.AngleParameters;
import org.lagsim.model.IlluminationParameters;
import org.lagsim.model.SimFrame;
import org.lagsim.optics.Optics;
import org.lagsim.recon.ReconstructionPlan;

import java.util.ArrayList;
import java.util.List;

/**
 * Every check of one channel, computed on the same frame, background and illumination estimate
 * the reconstruction uses: intensity profile (whole acquisition), motion and illumination
 * variation, Fourier projections, MCNR map, and, when a result is given, its histogram, Fourier
 * plot and modulation contrast map; then the verdict.
 */
public final class ChannelCheck {
    private final int channel;
    private final Optics optics;
    private final String patternProblem;
    private final IlluminationParameters params;
    private final NoiseModel noise;
    private final IntensityProfile intensity;
    private final MotionCheck motion;
    private final ModulationMap mcnr;
    private final Picture fourierProjections;
    private final ReconCheck recon;
    private final Lazy<Picture> mcMap;
    private final Verdict verdict;
    private final int[] frame;         // {z, t} of the estimation frame, 0-based, or null when not given
    private final FrameSeries series;  // every SIM frame of the channel, or null
    private final OutOfFocusLight outOfFocus; // of the checked frame, or null without an estimate

    private ChannelCheck(int channel, Optics optics, String patternProblem, IlluminationParameters params, NoiseModel noise,
                         IntensityProfile intensity, MotionCheck motion, ModulationMap mcnr, Picture fourierProjections,
                         ReconCheck recon, Lazy<Picture> mcMap, int[] frame, FrameSeries series, OutOfFocusLight outOfFocus) {
        this.outOfFocus = outOfFocus;
        this.channel = channel;
        this.optics = optics;
        this.patternProblem = patternProblem;
        this.params = params;
        this.noise = noise;
        this.intensity = intensity;
        this.motion = motion;
        this.mcnr = mcnr;
        this.fourierProjections = fourierProjections;
        this.recon = recon;
        this.mcMap = mcMap;
        this.frame = frame;
        this.series = series;
        this.verdict = Verdict.of(this);
    }

    /** A reconstructed result to check: the image on the 2x grid and, when known, the plan that made it. */
    public static final class Result {
        final float[] image;
        final int width, height;
        final ReconstructionPlan plan;
        /** True when image is plan's own reconstruction of the checked frame (the noise floor then reuses it). */
        final boolean ofPlan;

        /**
         * @param plan the plan of the result (same optics, estimate and filter settings), or null when
         *     it is unknown: then the resolution is not measured
         */
        public Result(float[] image, int width, int height, ReconstructionPlan plan) { this(image, width, height, plan, false); }

        private Result(float[] image, int width, int height, ReconstructionPlan plan, boolean ofPlan) {
            if (image.length != width * height) throw new IllegalArgumentException("result has " + image.length + " pixels for " + width + "x" + height);
            this.image = image;
            this.width = width;
            this.height = height;
            this.plan = plan;
            this.ofPlan = ofPlan;
        }

        /** The plan's reconstruction of frame (the result a batch wrote for it). */
        public static Result ofPlan(ReconstructionPlan plan, SimFrame frame, double background) {
            return new Result(plan.reconstruct(frame, background), plan.outputWidth(), plan.outputHeight(), plan, true);
        }
    }

    /**
     * @param channel 1-based channel number
     * @param frame the SIM frame the pattern was estimated on
     * @param background the camera offset the reconstruction subtracts
     * @param params the estimate the reconstruction uses, or null when the pattern was not found
     * @param patternProblem why there is no estimate (null when there is one)
     * @param intensity the intensity profile of the whole acquisition, or null to leave it out
     * @param result the result of this frame, or null for raw checks only
     */
    public static ChannelCheck run(int channel, SimFrame frame, Optics optics, double background, IlluminationParameters params,
                                   String patternProblem, IntensityProfile intensity, Result result) {
        RawSpectra rs = new RawSpectra(frame, optics, background);
        NoiseModel noise = NoiseModel.measure(rs);
        MotionCheck motion = MotionCheck.measure(rs, params, noise);
        ModulationMap mcnr = ModulationMap.measure(rs, phases(frame, params), noise);
        Picture fp = FourierProjections.picture(rs, params);
        ReconCheck rc = null;
        Lazy<Picture> mcm = null;
        if (result != null) {
            float[][] floor = result.plan != null ? NoiseFloor.reconstruct(result.plan, frame, background, noise, result.ofPlan ? result.image : null)
                    : new float[2][];
            rc = ReconCheck.measure(result.image, result.width, result.height, optics, params, floor[0], floor[1]);
            boolean[] saturated = ModulationMap.saturated(frame);
            mcm = new Lazy<>(() -> ReconCheck.modulationContrastMap(result.image, result.width, result.height, mcnr, saturated,
                    optics.pixelNm() * frame.width() / result.width / 1000));
        }
        OutOfFocusLight oof = params == null ? null : OutOfFocusLight.measure(frame, optics, background, params);
        return new ChannelCheck(channel, optics, params == null && patternProblem == null ? "no estimate given" : patternProblem, params,
                noise, intensity, motion, mcnr, fp, rc, mcm, null, null, oof);
    }

    /**
     * The same checks, told which SIM frame they ran on and, for a series, the motion and MCNR of
     * every frame (the verdict then also counts the worst motion and the median MCNR).
     * @param z 0-based slice of the estimation frame
     * @param t 0-based time point of the estimation frame
     * @param series every frame of the channel, or null
     */
    public ChannelCheck atFrame(int z, int t, FrameSeries series) {
        return new ChannelCheck(channel, optics, patternProblem, params, noise, intensity, motion, mcnr, fourierProjections, recon, mcMap,
                new int[] {z, t}, series, outOfFocus);
    }

    /** The estimated phases, or equidistant ones when there is no estimate. */
    static double[][] phases(SimFrame frame, IlluminationParameters params) {
        double[][] phases = new double[frame.nAngles()][];
        for (int a = 0; a < phases.length; a++)
            phases[a] = params != null ? params.angle(a).phases() : AngleParameters.equidistantPhases(0, frame.nPhases());
        return phases;
    }

    public int channel() { return channel; }
    public Optics optics() { return optics; }
    /** Why the pattern could not be estimated, or null. */
    public String patternProblem() { return patternProblem; }
    /** The estimate the checks used, or null. */
    public IlluminationParameters parameters() { return params; }
    public NoiseModel noise() { return noise; }
    public IntensityProfile intensity() { return intensity; }
    public MotionCheck motion() { return motion; }
    public ModulationMap mcnr() { return mcnr; }
    public Picture fourierProjections() { return fourierProjections; }
    public ReconCheck recon() { return recon; }
    public Picture modulationContrastMap() { return mcMap == null ? null : mcMap.get(); }
    public Verdict verdict() { return verdict; }
    /** The out-of-focus light of the checked frame, null without an estimate. */
    public OutOfFocusLight outOfFocus() { return outOfFocus; }
    /** {z, t} (0-based) of the SIM frame these checks ran on, or null when the caller did not say. */
    public int[] frame() { return frame == null ? null : frame.clone(); }
    /** Motion and MCNR of every SIM frame of the channel, or null (one frame, or not measured). */
    public FrameSeries series() { return series; }

    public Picture mcnrPicture() { return mcnr.picture(optics.pixelNm() / 1000); }

    /** Every plot of this channel (intensity profile, and for a result its histogram and radial profile). */
    public List<PlotData> plots() {
        List<PlotData> p = new ArrayList<>();
        if (intensity != null) p.add(intensity.plot(channel));
        if (recon != null) {
            p.add(recon.histogram());
            p.add(recon.radialProfile());
        }
        return p;
    }

    /** Every picture of this channel, plots rendered, in report order. */
    public List<Picture> pictures() {
        List<Picture> out = new ArrayList<>();
        if (intensity != null) out.add(intensity.plot(channel).render(720, 420));
        out.add(motion.picture());
        out.add(fourierProjections);
        out.add(mcnrPicture());
        if (recon != null) {
            out.add(recon.histogram().render(720, 420));
            out.add(recon.fourierPlot());
            out.add(recon.radialProfile().render(720, 420));
            out.add(mcMap.get());
        }
        return out;
    }
}
