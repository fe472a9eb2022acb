package org.lagsim.ij;

import ij.ImagePlus;
import ij.gui.Plot;
import ij.io.FileInfo;
import ij.measure.Calibration;
import ij.measure.ResultsTable;
import ij.process.ColorProcessor;
import ij.process.FloatProcessor;
import org.lagsim.batch.ReconstructionRequest;
import org.lagsim.batch.StackReconstruction;
import org.lagsim.check.ChannelCheck;
import org.lagsim.check.FrameSeries;
import org.lagsim.check.IntensityProfile;
import org.lagsim.check.McnrScale;
import org.lagsim.check.Picture;
import org.lagsim.check.PlotData;
import org.lagsim.layout.FileNameConventions;
import org.lagsim.layout.RawLayout;
import org.lagsim.model.IlluminationParameters;
import org.lagsim.model.SimFrame;
import org.lagsim.optics.Optics;
import org.lagsim.recon.Background;
import org.lagsim.recon.FilterSettings;
import org.lagsim.recon.ReconstructionPlan;

import java.awt.Color;
import java.awt.Rectangle;
import java.io.File;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;

/**
 * SIM check on ImageJ images: runs the core checks per channel on the frame, background and
 * estimate the reconstruction would use, and turns their pictures into calibrated ImageJ images
 * and their plots into ImageJ plots, with one results-table row per channel.
 */
public final class IjCheck {
    private IjCheck() {}

    /**
     * @param recon the reconstruction of raw (2x sampling, same channels; of the whole field or of the
     *     raw image's selection), or null for raw checks only
     * @throws IllegalArgumentException for images that are not raw SIM data or a result that does not match
     */
    public static List<ChannelCheck> run(ImagePlus raw, LagSimSettings s, ImagePlus recon) {
        SimImages src = SimImages.of(raw, s.rawOrder, region(raw, s, recon), s.cameraLayout());
        RawLayout l = src.layout();
        if (recon != null) checkResult(raw, src, recon);
        ReconstructionRequest req = s.request(l.channels(), false, org.lagsim.batch.Sectioning.OFF);
        List<ChannelCheck> out = new ArrayList<>();
        for (int c = 0; c < l.channels(); c++) {
            int z, t;
            double bg;
            IlluminationParameters params = null;
            FilterSettings filters = req.filters();
            String problem = null;
            try {
                StackReconstruction.ChannelEstimate e = StackReconstruction.estimate(l, src, req, c);
                z = e.slice;
                t = e.frame;
                bg = e.background;
                filters = e.filters;
                // A pattern not found in some angle: the estimator's reason (which angles, why) is the check's.
                if (e.report.patternFound()) params = e.parameters;
                else problem = e.report.noPatternMessage();
            } catch (IllegalArgumentException e) {
                problem = e.getMessage();
                t = req.estimationFrame() > 0 ? Math.min(l.frames(), req.estimationFrame()) - 1 : 0;
                z = req.estimationSlice() > 0 ? Math.min(l.slices(), req.estimationSlice()) - 1 : StackReconstruction.sharpestSlice(l, src, c, t);
                bg = req.estimateBackground() ? Background.estimate(src.frame(c, z, t)) : req.background();
            }
            float[] img = null;
            if (recon != null) {
                boolean series = recon.getNSlices() * recon.getNFrames() > 1;
                img = (float[]) recon.getStack().getProcessor(recon.getStackIndex(c + 1, series ? z + 1 : 1, series ? t + 1 : 1))
                        .convertToFloatProcessor().getPixels();
            }
            out.add(channel(src, req, c, z, t, bg, params, filters, problem, img, false));
        }
        return out;
    }

    /**
     * The checks of a batch result, on the estimates its reconstruction used (no second estimate):
     * each channel's estimation frame reconstructed again with its plan, the frame the result holds.
     */
    public static List<ChannelCheck> ofResult(ImagePlus raw, LagSimSettings s, List<StackReconstruction.ChannelEstimate> estimates) {
        SimImages src = SimImages.of(raw, s.rawOrder, null, s.cameraLayout());
        ReconstructionRequest req = s.request(src.layout().channels(), false, org.lagsim.batch.Sectioning.OFF);
        List<ChannelCheck> out = new ArrayList<>();
        for (StackReconstruction.ChannelEstimate e : estimates)
            out.add(channel(src, req, e.channel, e.slice, e.frame, e.background, e.parameters, e.filters, null, null, true));
        return out;
    }

    /**
     * Every check of channel c on SIM frame (z, t), with the result img of that frame, or with the
     * plan's own reconstruction of it (reconstruct), or raw checks only; and, for a series, the
     * motion and MCNR of every frame.
     */
    private static ChannelCheck channel(SimImages src, ReconstructionRequest req, int c, int z, int t, double bg, IlluminationParameters params,
                                        FilterSettings filters, String problem, float[] img, boolean reconstruct) {
        RawLayout l = src.layout();
        Optics o = req.optics(c);
        SimFrame f = src.frame(c, z, t);
        IntensityProfile ip = IntensityProfile.measure(l, c, src::frame, bg);
        ReconstructionPlan plan = params == null || (img == null && !reconstruct) ? null : ReconstructionPlan.create(src.width(), src.height(), o, params, filters);
        ChannelCheck.Result r = reconstruct && plan != null ? ChannelCheck.Result.ofPlan(plan, f, bg)
                : img == null ? null : new ChannelCheck.Result(img, 2 * src.width(), 2 * src.height(), plan);
        ChannelCheck cc = ChannelCheck.run(c + 1, f, o, bg, params, problem, ip, r);
        FrameSeries fs = l.slices() * l.frames() > 1 ? FrameSeries.measure(src::frame, c, l.slices(), l.frames(), o, bg, params, cc) : null;
        return cc.atFrame(z, t, fs);
    }

    /**
     * The raw region the checks read: the whole field when a result of that size is given, else the
     * raw image's selection (a result made from a selection, as the Parameter chooser makes them;
     * LAG SIM reconstructs a selection the same way when there is no result).
     */
    static Rectangle region(ImagePlus raw, LagSimSettings s, ImagePlus recon) {
        if (recon != null) {
            SimImages full = SimImages.of(raw, s.rawOrder, null, s.cameraLayout());
            if (recon.getWidth() == 2 * full.width() && recon.getHeight() == 2 * full.height()) return null;
        }
        return SimImages.roiBounds(raw);
    }

    private static void checkResult(ImagePlus raw, SimImages src, ImagePlus recon) {
        RawLayout l = src.layout();
        Rectangle crop = src.crop();
        boolean cropped = crop.width != raw.getWidth() || crop.height != raw.getHeight();
        if (recon.getWidth() != 2 * src.width() || recon.getHeight() != 2 * src.height())
            throw new IllegalArgumentException("'" + recon.getTitle() + "' is " + recon.getWidth() + "x" + recon.getHeight() + " px; the result of '"
                    + raw.getTitle() + "'" + (cropped ? " within its selection (" + crop.width + "x" + crop.height + " px at " + crop.x + "," + crop.y + ")" : "")
                    + " is " + 2 * src.width() + "x" + 2 * src.height() + " px: choose the reconstruction of this raw image, or, for a result made "
                    + "from a selection, draw that selection on the raw image (Edit > Selection > Restore Selection) and run the check again");
        if (recon.getNChannels() != l.channels())
            throw new IllegalArgumentException("'" + recon.getTitle() + "' has " + recon.getNChannels() + " channel(s) but '" + raw.getTitle() + "' gives "
                    + l.channels() + (l.parts() > 1 ? " (its " + l.parts() + " camera parts count as channels)" : "")
                    + ": choose the result of every channel of this raw image, made with the same layout");
        int rs = recon.getNSlices(), rt = recon.getNFrames();
        if (rs * rt > 1 && (rs != l.slices() || rt != l.frames()))
            throw new IllegalArgumentException("'" + recon.getTitle() + "' has " + rs + " slice(s) and " + rt + " time point(s); '" + raw.getTitle() + "' has "
                    + l.slices() + " and " + l.frames() + " of SIM frames: choose the result of this raw image, or one frame of it "
                    + "(for a Parameter chooser comparison, Image > Duplicate the test to check)");
    }

    /** A picture as an RGB image with its calibration (um, or for spectra 1/um along x and y with the origin at zero frequency). */
    public static ImagePlus image(Picture p, String prefix) {
        ImagePlus imp = new ImagePlus(prefix + p.name(), new ColorProcessor(p.width(), p.height(), p.rgb().clone()));
        if (Double.isFinite(p.pixelWidth())) {
            Calibration cal = imp.getCalibration();
            cal.pixelWidth = p.pixelWidth();
            cal.pixelHeight = p.pixelHeight();
            cal.setUnit(p.unit().equals("um") ? "micron" : p.unit());
            cal.xOrigin = p.originX();
            cal.yOrigin = p.originY();
        }
        imp.setProperty("Info", p.title());
        return imp;
    }

    /** A plot as an ImageJ plot (points or lines per series, log y when asked, markers as dotted lines). */
    public static Plot plot(PlotData d, String prefix) {
        Plot plot = new Plot(prefix + d.name(), d.xLabel(), d.yLabel());
        double lo = Double.POSITIVE_INFINITY, hi = Double.NEGATIVE_INFINITY;
        for (PlotData.Series s : d.series()) {
            plot.setColor(new Color(s.rgb));
            plot.addPoints(s.x, s.y, s.points ? Plot.CIRCLE : Plot.LINE);
            if (s.label != null) plot.setLabel(-1, s.label);
            for (double v : s.y) if (Double.isFinite(v) && (!d.logY() || v > 0)) { lo = Math.min(lo, v); hi = Math.max(hi, v); }
        }
        if (d.logY()) plot.setLogScaleY();
        for (PlotData.Marker m : d.markers()) {
            plot.setColor(new Color(m.rgb));
            plot.drawDottedLine(m.x, lo, m.x, hi, 2);
            plot.addText(m.label, m.x, hi);
        }
        plot.addLegend(null);
        return plot;
    }

    /** The float MCNR map as a 32-bit image, calibrated, displayed from 0 to the top of the colour scale. */
    public static ImagePlus mcnrMap(ChannelCheck c, String prefix) {
        ImagePlus imp = new ImagePlus(prefix + "MCNR_c" + c.channel(), new FloatProcessor(c.mcnr().width(), c.mcnr().height(), c.mcnr().map().clone()));
        Calibration cal = imp.getCalibration();
        cal.pixelWidth = cal.pixelHeight = c.optics().pixelNm() / 1000;
        cal.setUnit("micron");
        imp.setDisplayRange(0, McnrScale.MAX);
        return imp;
    }

    /** One row per channel with every value check.json holds. */
    public static ResultsTable table(List<ChannelCheck> checks) {
        ResultsTable rt = new ResultsTable();
        for (ChannelCheck c : checks) {
            rt.incrementCounter();
            rt.addValue("Channel", c.channel());
            rt.addValue("Verdict", c.verdict().level().label());
            if (c.intensity() != null) {
                rt.addValue("Decay per plane", c.intensity().decayPerPlane());
                double[] r = c.intensity().angleRatio();
                for (int a = 0; a < r.length; a++) rt.addValue("Angle " + (a + 1) + " ratio", r[a]);
                rt.addValue("Flicker", c.intensity().flicker());
            }
            rt.addValue("Max shift (px)", c.motion().maxShiftPx());
            rt.addValue("Angle NRMSE", c.motion().angleNrmse());
            rt.addValue("Feature MCNR", c.mcnr().featureMean());
            if (c.recon() != null) {
                rt.addValue("MMR", c.recon().mmr());
                rt.addValue("Negative fraction", c.recon().negativeFraction());
                rt.addValue("Resolution (nm)", c.recon().resolutionNm());
                rt.addValue("Artefact spots", c.recon().artefactSpots().size());
            }
            rt.addValue("Out-of-focus light", c.outOfFocus() != null && c.outOfFocus().measurable() ? c.outOfFocus().fraction() : Double.NaN);
            rt.addValue("Reasons", String.join("; ", c.verdict().reasons()));
            rt.addValue("Information", String.join("; ", c.verdict().information()));
        }
        return rt;
    }

    /** The files the images were opened from (never to be written over by the check's files). */
    public static List<Path> files(ImagePlus... images) {
        List<Path> out = new ArrayList<>();
        for (ImagePlus imp : images) {
            FileInfo fi = imp == null ? null : imp.getOriginalFileInfo();
            if (fi != null && fi.directory != null && fi.fileName != null) out.add(new File(fi.directory, fi.fileName).toPath());
        }
        return out;
    }

    /** Prefix of the windows: the raw image's base name. */
    public static String prefix(ImagePlus raw) { return FileNameConventions.baseName(raw.getTitle()) + "_"; }
}
