package org.lagsim.ij;

import com.google.gson.GsonBuilder;
import ij.ImagePlus;
import ij.io.FileInfo;
import org.lagsim.align.AlignmentJson;
import org.lagsim.align.ChannelAlignment;
import org.lagsim.batch.Cancellation;
import org.lagsim.batch.ProgressListener;
import org.lagsim.batch.ReconstructionRequest;
import org.lagsim.batch.StackReconstruction;
import org.lagsim.estimate.OutOfFocusLight;
import org.lagsim.estimate.QualityReport;
import org.lagsim.layout.FileNameConventions;
import org.lagsim.layout.RawLayout;
import org.lagsim.layout.RawOrder;
import org.lagsim.model.AngleParameters;
import org.lagsim.recon.FilterSettings;
import org.lagsim.recon.Widefield;

import ij.plugin.FileInfoVirtualStack;
import org.lagsim.io.AtomicFiles;
import org.lagsim.io.TiffStackWriter;
import org.lagsim.layout.RawLayout;

import java.awt.Rectangle;
import java.io.IOException;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * Reconstructs a raw ImagePlus with LAG SIM settings and turns the core result into a documented
 * result image (Info text) and a JSON report (parameters, estimates, warnings). Shared by Fast LAG
 * SIM, the Parameter chooser, the LAG SIM dialog and its batch mode.
 */
public final class IjReconstruction {
    /** The result image (null when it was only written to a file) with its report. */
    public static final class Outcome {
        public final ImagePlus image;
        public final StackReconstruction.Summary result;
        public final String info;
        public final String json;

        Outcome(ImagePlus image, StackReconstruction.Summary result, String info, String json) {
            this.image = image;
            this.result = result;
            this.info = info;
            this.json = json;
        }
    }

    private IjReconstruction() {}

    /** The file name the image came from, or its title. */
    public static String fileName(ImagePlus imp) {
        FileInfo fi = imp.getOriginalFileInfo();
        return fi != null && fi.fileName != null && !fi.fileName.isEmpty() ? fi.fileName : imp.getTitle();
    }

    /**
     * Emission wavelengths from the image's file name, formatted for the emission field, when they
     * fit its channel count (one for all, or one per channel or per Optosplit part: 1, 2 or 3 per
     * raw channel); null otherwise.
     */
    public static String emissionsFromName(ImagePlus imp) {
        List<Double> em = FileNameConventions.emissions(fileName(imp));
        int nC = imp.getNChannels();
        if (em.isEmpty() || (em.size() != 1 && (em.size() % nC != 0 || em.size() > 3 * nC))) return null;
        return LagSimSettings.formatEmissions(em);
    }

    /**
     * The widefield hyperstack (sum of the raw planes of every SIM frame, raw sampling) titled
     * name_WF. The sum does not depend on the raw order.
     * @param fallbackReason when it stands in for a SIM result, why (said in its Info), else null
     */
    public static ImagePlus widefield(ImagePlus raw, String fallbackReason) {
        SimImages src = SimImages.of(raw, RawOrder.PHASES_FASTEST, null);
        RawLayout l = src.layout();
        float[][] out = new float[l.simFrameCount()][];
        for (int t = 0; t < l.frames(); t++)
            for (int z = 0; z < l.slices(); z++)
                // Checked like a reconstruction's input: a NaN pixel would otherwise make a silent NaN image.
                for (int c = 0; c < l.channels(); c++) out[l.resultIndex(c, z, t)] = Widefield.sum(StackReconstruction.checkedFrame(l, src, c, z, t, null));
        String info = (fallbackReason == null ? "LAG SIM fast widefield" : "LAG SIM widefield fallback, not a SIM reconstruction: " + fallbackReason)
                + "\nEach plane is the sum of the " + l.planesPerFrame() + " raw planes of one SIM frame\nSource: "
                + fileName(raw) + "\nRaw layout: " + l + "\n";
        return ResultImages.hyperstack(FileNameConventions.baseName(raw.getTitle()) + "_WF", raw, l, out, src.width(), src.height(), 1, info);
    }

    /** Title of the result: the raw title without extension plus "_SIM". */
    public static String resultTitle(ImagePlus imp) { return FileNameConventions.baseName(imp.getTitle()) + "_SIM"; }

    /** What a reconstruction reads and how: the frame source, the request and the channel alignment (or null). */
    private static final class Prepared {
        final SimImages source;
        final ReconstructionRequest request;
        final ChannelAlignment alignment;
        final String alignmentFile;

        Prepared(SimImages source, ReconstructionRequest request, ChannelAlignment alignment, String alignmentFile) {
            this.source = source;
            this.request = request;
            this.alignment = alignment;
            this.alignmentFile = alignmentFile;
        }

        double outputPixelNm() { return request.optics(0).pixelNm() / 2; }

        /** Aligns the channels of one or more whole sets of channel images in place. */
        void align(float[][] images, int width, int height) {
            if (alignment != null) alignment.apply(images, width, height, outputPixelNm());
        }

        String alignmentNote() { return alignment == null ? "" : AlignmentImages.note(alignmentFile, alignment).trim() + "\n"; }
    }

    private static Prepared prepare(ImagePlus imp, LagSimSettings settings, boolean adaptiveWiener, Rectangle crop, boolean forgiving,
                                    ProgressListener listener) {
        SimImages source = SimImages.of(imp, settings.rawOrder, crop, settings.cameraLayout());
        if (source.layout().parts() > 1) listener.log("LAG SIM: camera parts " + source.parts());
        if (forgiving && (settings.estimationSlice > source.layout().slices() || settings.estimationFrame > source.layout().frames())) {
            listener.log("LAG SIM: " + imp.getTitle() + " has " + source.layout().slices() + " slice(s) and " + source.layout().frames()
                    + " frame(s) of SIM frames, fewer than the estimation slice/frame asked for: estimating on the sharpest slice of the first frame");
            settings = settings.copy();
            settings.estimationSlice = 0;
            settings.estimationFrame = 0;
        }
        if (source.detected() != null) {
            listener.log("LAG SIM: raw order detected: " + source.detected()
                    + (source.detected().isConfident() ? "" : "; the data do not tell the orders apart clearly: set the raw order yourself if the result looks wrong"));
        }
        ReconstructionRequest req = settings.request(source.layout().channels(), adaptiveWiener);
        ChannelAlignment a = null;
        if (!settings.alignment.isEmpty()) {
            try {
                a = AlignmentJson.read(Paths.get(settings.alignment)).forRegions(source.parts().regions());
            } catch (IOException e) {
                throw new IllegalArgumentException(e.getMessage());
            }
            String warning = a.check(source.layout().channels(), 2 * source.width(), 2 * source.height(), req.optics(0).pixelNm() / 2);
            if (warning != null) listener.log("LAG SIM: WARNING: " + warning);
            listener.log("LAG SIM: " + AlignmentImages.note(settings.alignment, a).trim());
        }
        return new Prepared(source, req, a, settings.alignment);
    }

    /**
     * Reconstructs into a result image: in memory when it fits, otherwise written frame by frame
     * to a TIFF in ImageJ's temporary folder and opened from there as a virtual stack (logged).
     * @param forgiving for batch runs over mixed files: an estimation slice or frame the file does
     *     not have falls back to the automatic choice (logged) instead of failing the file
     */
    public static Outcome reconstruct(ImagePlus imp, LagSimSettings settings, boolean adaptiveWiener, Rectangle crop, boolean forgiving,
                                      StackReconstruction.QualityGate gate, ProgressListener listener, Cancellation cancel) throws IOException {
        Prepared p = prepare(imp, settings, adaptiveWiener, crop, forgiving, listener);
        RawLayout l = p.source.layout();
        long bytes = 16L * p.source.width() * p.source.height() * l.simFrameCount();
        long free = ResultMemory.available();
        if (bytes > free) {
            Path dir = Paths.get(System.getProperty("java.io.tmpdir"), "LAG_SIM");
            Path file = dir.resolve(resultTitle(imp) + ".tif");
            listener.log(String.format(Locale.ROOT, "LAG SIM: the result (%s) would not fit in memory (%s free): writing it frame by frame to %s "
                    + "and opening it from there as a virtual stack (frames are read from disk as you browse; save it elsewhere to keep it)",
                    ResultMemory.text(bytes), ResultMemory.text(free), file));
            AtomicFiles.ensureFolder(dir);
            Outcome[] written = new Outcome[1];
            AtomicFiles.write(file, tmp -> written[0] = reconstructToFile(imp, p, gate, tmp, listener, cancel));
            Outcome o = written[0];
            ImagePlus virtual = FileInfoVirtualStack.openVirtual(file.toString());
            if (virtual == null) throw new IOException("could not open the result " + file + " as a virtual stack");
            virtual.setTitle(resultTitle(imp));
            return new Outcome(virtual, o.result, o.info, o.json);
        }
        StackReconstruction.Result r = StackReconstruction.run(l, p.source, p.request, gate, listener, cancel);
        if (p.alignment != null) listener.progress(1, Double.NaN, "aligning the channels");
        p.align(r.frames, r.width, r.height);
        String info = info(imp, p.source, p.request, r) + p.alignmentNote();
        ImagePlus out = ResultImages.hyperstack(resultTitle(imp), imp, l, r.frames, r.width, r.height, 2, info);
        return new Outcome(out, r, info, json(imp, p.source, p.request, r, p.alignmentFile));
    }

    /**
     * Reconstructs straight into a TIFF written at the given path as frames finish, holding no
     * frames in memory: for batch runs and long time series. Give it a temporary name that is
     * renamed when complete (SafeOutput, AtomicFiles). The outcome has no image.
     */
    public static Outcome reconstructToFile(ImagePlus imp, LagSimSettings settings, boolean adaptiveWiener, boolean forgiving,
                                            StackReconstruction.QualityGate gate, Path file, ProgressListener listener, Cancellation cancel) throws IOException {
        return reconstructToFile(imp, prepare(imp, settings, adaptiveWiener, null, forgiving, listener), gate, file, listener, cancel);
    }

    private static Outcome reconstructToFile(ImagePlus imp, Prepared p, StackReconstruction.QualityGate gate, Path file,
                                             ProgressListener listener, Cancellation cancel) throws IOException {
        RawLayout l = p.source.layout();
        int nC = l.channels();
        double pixelNm = TiffIO.pixelNm(imp.getCalibration()) / 2;
        TiffStackWriter[] writer = new TiffStackWriter[1];
        // The channels of one (slice, frame) arrive one after another: aligned as a set, then written.
        float[][] set = new float[nC][];
        int[] size = new int[2];
        StackReconstruction.Summary r;
        boolean complete = false;
        try {
            r = StackReconstruction.run(l, p.source, p.request, gate, new StackReconstruction.FrameSink() {
                @Override
                public void begin(StackReconstruction.Summary estimated) throws IOException {
                    size[0] = estimated.width;
                    size[1] = estimated.height;
                    writer[0] = new TiffStackWriter(file, estimated.width, estimated.height, nC, l.slices(), l.frames(), pixelNm,
                            info(imp, p.source, p.request, estimated) + p.alignmentNote());
                }

                @Override
                public void accept(int c, int z, int t, float[] image) throws IOException {
                    set[c] = image;
                    if (c < nC - 1) return;
                    p.align(set, size[0], size[1]);
                    for (float[] im : set) writer[0].write(im);
                }
            }, listener, cancel);
            complete = true;
        } finally {
            if (writer[0] != null) {
                if (complete) writer[0].close();
                else writer[0].discard();
            }
        }
        return new Outcome(null, r, info(imp, p.source, p.request, r) + p.alignmentNote(), json(imp, p.source, p.request, r, p.alignmentFile));
    }

    static String info(ImagePlus imp, SimImages source, ReconstructionRequest req, StackReconstruction.Summary r) {
        StringBuilder s = new StringBuilder("LAG SIM reconstruction\n");
        s.append("Source: ").append(fileName(imp)).append('\n');
        if (source.crop().width != imp.getWidth() || source.crop().height != imp.getHeight())
            s.append("Region: ").append(source.crop().x).append(',').append(source.crop().y).append(' ')
                    .append(source.crop().width).append('x').append(source.crop().height).append('\n');
        s.append("Raw layout: ").append(source.layout()).append('\n');
        if (source.layout().parts() > 1) s.append(AlignmentImages.CAMERA_PARTS).append(source.parts()).append('\n');
        s.append(AlignmentImages.SETTINGS).append(req).append('\n');
        for (StackReconstruction.ChannelEstimate e : r.estimates) s.append(e.text()).append('\n');
        List<String> w = r.warnings();
        s.append(w.isEmpty() ? "No warnings.\n" : w.size() + " warning(s), see above.\n");
        return s.toString();
    }

    static String json(ImagePlus imp, SimImages source, ReconstructionRequest req, StackReconstruction.Summary r, String alignmentFile) {
        Map<String, Object> root = new LinkedHashMap<>();
        root.put("source", fileName(imp));
        root.put("layout", source.layout().toString());
        if (source.layout().parts() > 1) root.put("camera_parts", source.parts().toString());
        root.put("lens", req.lens().label());
        root.put("slm_mode", req.mode().label());
        root.put("output_pixel_size_um", imp.getCalibration().pixelWidth / 2);
        if (!alignmentFile.isEmpty()) root.put("alignment_file", alignmentFile);
        List<Object> channels = new ArrayList<>();
        for (StackReconstruction.ChannelEstimate e : r.estimates) {
            Map<String, Object> ch = new LinkedHashMap<>();
            ch.put("channel", e.channel + 1);
            ch.put("optics", req.optics(e.channel).toString());
            ch.put("emission_nm", req.optics(e.channel).emissionNm());
            ch.put("background_adu", e.background);
            ch.put("estimation_slice", e.slice + 1);
            ch.put("estimation_frame", e.frame + 1);
            ch.put("filter", filterMap(e.filters));
            ch.put("expected_gain", Double.isNaN(e.report.expectedGain()) ? null : e.report.expectedGain());
            List<Object> angles = new ArrayList<>();
            for (int i = 0; i < e.parameters.nAngles(); i++) {
                AngleParameters a = e.parameters.angle(i);
                QualityReport.Angle q = e.report.angles().get(i);
                Map<String, Object> m = new LinkedHashMap<>();
                m.put("k_cycles_per_px", new double[] {a.kx(), a.ky()});
                m.put("k_per_um", q.kPerUm);
                m.put("angle_rad", a.angleRad());
                m.put("period_nm", q.periodNm);
                m.put("phases_rad", a.phases());
                m.put("modulation", a.modulation());
                m.put("resolution_gain", q.gain);
                angles.add(m);
            }
            ch.put("angles", angles);
            OutOfFocusLight oof = e.report.outOfFocus();
            ch.put("out_of_focus_fraction", oof == null || !oof.measurable() ? null : oof.fraction());
            ch.put("optical_sectioning", e.sectioning);
            ch.put("warnings", e.warnings());
            channels.add(ch);
        }
        root.put("channels", channels);
        root.put("warnings", r.warnings());
        return new GsonBuilder().setPrettyPrinting().serializeSpecialFloatingPointValues().create().toJson(root);
    }

    static Map<String, Object> filterMap(FilterSettings f) {
        Map<String, Object> m = new LinkedHashMap<>();
        m.put("filter_scheme", f.scheme().label());
        m.put("wiener_parameter", f.wienerParameter());
        m.put("apodisation_cutoff", f.apoCutoff());
        m.put("apodisation_strength", f.apoStrength());
        m.put("rl_steps", f.rlSteps());
        m.put("otf_attenuation", f.attenuation());
        m.put("attenuation_strength", f.attStrength());
        m.put("attenuation_fwhm_per_um", f.attFwhm());
        return m;
    }

    /** A short label of the filter settings, for comparison slices. */
    public static String shortLabel(FilterSettings f) {
        StringBuilder s = new StringBuilder(f.scheme().label());
        if (!f.scheme().rlOut()) s.append(String.format(Locale.ROOT, ", w=%.3g, apo %.2g/%.2g", f.wienerParameter(), f.apoCutoff(), f.apoStrength()));
        if (f.scheme().rlIn() || f.scheme().rlOut()) s.append(", RL steps ").append(f.rlSteps());
        if (f.attenuation()) s.append(String.format(Locale.ROOT, ", att %.4g/%.3g", f.attStrength(), f.attFwhm()));
        return s.toString();
    }
}
