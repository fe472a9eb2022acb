package org.lagsim.check;

import com.google.gson.GsonBuilder;
import com.google.gson.JsonArray;
import com.google.gson.JsonElement;
import com.google.gson.JsonNull;
import com.google.gson.JsonObject;
import com.google.gson.JsonPrimitive;
import org.lagsim.batch.SafeOutput;
import org.lagsim.fpb.PngEncoder;

import java.io.BufferedOutputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Base64;
import java.util.List;
import java.util.Locale;

/**
 * Writes the checks of an acquisition: {@code <stem>check.json} (the keys docs/sim-check.md lists),
 * the MCNR map of each channel as a 32-bit TIFF, and optionally one PNG per picture and a
 * self-contained HTML page (pictures inline, readable offline). Every file goes through a
 * SafeOutput: written under a temporary name, renamed when complete, never over an input.
 */
public final class CheckFiles {
    private CheckFiles() {}

    /** File names of one channel's pictures: {@code <stem><picture>_c<channel>.png}. */
    public static String pictureFile(String stem, Picture p, int channel) { return stem + p.name() + "_c" + channel + ".png"; }

    public static String mapFile(String stem, int channel) { return stem + "mcnr_map_c" + channel + ".tif"; }

    /**
     * @param out the folder to write into (it refuses to write over the raw or result files)
     * @param stem prefix of every file name ("" gives check.json; "cells_" gives cells_check.json)
     * @param pictures also write the PNGs and the HTML page
     * @return the files written
     */
    public static List<Path> write(SafeOutput out, String stem, List<ChannelCheck> checks, String source, boolean pictures) throws IOException {
        List<Path> written = new ArrayList<>();
        for (ChannelCheck c : checks) {
            ModulationMap m = c.mcnr();
            written.add(out.write(mapFile(stem, c.channel()), stream(o -> FloatTiff.write(m.map(), m.width(), m.height(), c.optics().pixelNm() / 1000, o))));
            if (!pictures) continue;
            for (Picture p : c.pictures())
                written.add(out.write(pictureFile(stem, p, c.channel()), stream(o -> PngEncoder.write(p.rgb(), p.width(), p.height(), false, o))));
        }
        written.add(out.writeText(stem + "check.json", new GsonBuilder().setPrettyPrinting().serializeNulls().create().toJson(json(checks, stem, source))));
        if (pictures) written.add(out.writeText(stem + "check.html", html(checks, source)));
        return written;
    }

    interface Body {
        void write(OutputStream out) throws IOException;
    }

    private static SafeOutput.Writer stream(Body body) {
        return path -> {
            try (OutputStream o = new BufferedOutputStream(Files.newOutputStream(path))) {
                body.write(o);
            }
        };
    }

    private static JsonElement num(double v) { return Double.isFinite(v) ? new JsonPrimitive(v) : JsonNull.INSTANCE; }

    private static JsonArray arr(double... v) {
        JsonArray a = new JsonArray();
        for (double x : v) a.add(num(x));
        return a;
    }

    /** The check.json tree. */
    public static JsonObject json(List<ChannelCheck> checks, String stem, String source) {
        JsonObject root = new JsonObject();
        if (source != null) root.addProperty("source", source);
        JsonArray chs = new JsonArray();
        for (ChannelCheck c : checks) {
            JsonObject o = new JsonObject();
            o.addProperty("channel", c.channel());
            if (c.frame() != null) {
                JsonObject ef = new JsonObject();
                ef.addProperty("c", c.channel());
                ef.addProperty("z", c.frame()[0] + 1);
                ef.addProperty("t", c.frame()[1] + 1);
                o.add("estimation_frame", ef);
            }
            FrameSeries fs = c.series();
            if (fs != null) o.add("frames", frames(fs));
            IntensityProfile ip = c.intensity();
            if (ip != null) {
                JsonObject i = new JsonObject();
                i.add("angle_ratio", arr(ip.angleRatio()));
                i.add("decay_per_plane", num(ip.decayPerPlane()));
                i.add("flicker", num(ip.flicker()));
                i.add("frame_variation", num(ip.frameVariation()));
                if (ip.singleFrame()) i.addProperty("decay_note", IntensityProfile.SINGLE_FRAME_NOTE);
                o.add("intensity", i);
            }
            MotionCheck mo = c.motion();
            JsonObject m = new JsonObject();
            m.add("max_shift_px", num(mo.maxShiftPx()));
            m.add("angle_nrmse", num(mo.angleNrmse()));
            m.addProperty("flagged", mo.flagged());
            m.add("max_angle_shift_px", num(mo.maxAngleShiftPx()));
            m.add("max_phase_shift_px", num(mo.maxPhaseShiftPx()));
            o.add("motion", m);
            JsonObject mc = new JsonObject();
            mc.add("feature_mean", num(c.mcnr().featureMean()));
            mc.addProperty("map", mapFile(stem, c.channel()));
            JsonArray per = new JsonArray();
            for (int a = 0; a < c.motion().angleCount(); a++) per.add(num(c.mcnr().angleFeatureMean(a)));
            mc.add("angle_feature_mean", per);
            mc.add("feature_threshold", num(c.mcnr().featureThreshold()));
            o.add("mcnr", mc);
            JsonObject nm = new JsonObject();
            nm.add("gain", num(c.noise().gain()));
            nm.add("read_variance", num(c.noise().readVariance()));
            nm.addProperty("measured", c.noise().measured());
            o.add("noise", nm);
            ReconCheck r = c.recon();
            if (r != null) {
                JsonObject ro = new JsonObject();
                ro.add("mmr", num(r.mmr()));
                ro.add("negative_fraction", num(r.negativeFraction()));
                ro.add("resolution_nm", num(r.resolutionNm()));
                JsonArray spots = new JsonArray();
                for (double[] s : r.artefactSpots()) spots.add(arr(s[0], s[1]));
                ro.add("artefact_spots", spots);
                o.add("recon", ro);
            }
            o.addProperty("verdict", c.verdict().level().label());
            JsonArray reasons = new JsonArray();
            for (String s : c.verdict().reasons()) reasons.add(s);
            o.add("reasons", reasons);
            JsonArray info = new JsonArray();
            for (String s : c.verdict().information()) info.add(s);
            o.add("information", info);
            if (c.outOfFocus() != null && c.outOfFocus().measurable()) o.addProperty("out_of_focus_fraction", c.outOfFocus().fraction());
            chs.add(o);
        }
        root.add("channels", chs);
        return root;
    }

    private static JsonObject frames(FrameSeries fs) {
        JsonObject f = new JsonObject();
        f.addProperty("count", fs.count());
        JsonObject sh = new JsonObject();
        sh.add("worst", num(fs.worstShiftPx()));
        sh.add("median", num(fs.medianShiftPx()));
        sh.add("worst_frame", zt(fs.worstShiftFrame()));
        sh.addProperty("flagged_frames", fs.flaggedFrames());
        f.add("max_shift_px", sh);
        JsonObject mc = new JsonObject();
        mc.add("worst", num(fs.worstMcnr()));
        mc.add("median", num(fs.medianMcnr()));
        mc.add("worst_frame", zt(fs.worstMcnrFrame()));
        f.add("mcnr_feature_mean", mc);
        return f;
    }

    private static JsonObject zt(int[] zt) {
        JsonObject o = new JsonObject();
        o.addProperty("z", zt[0] + 1);
        o.addProperty("t", zt[1] + 1);
        return o;
    }

    private static String esc(String s) {
        return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;").replace("\"", "&quot;");
    }

    /** One self-contained page: verdict and reasons, a table of values, every picture inline. */
    public static String html(List<ChannelCheck> checks, String source) throws IOException {
        StringBuilder h = new StringBuilder("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>SIM check")
                .append(source == null ? "" : " - " + esc(source)).append("</title>\n<style>body{font-family:sans-serif;margin:1.5em;max-width:1200px}"
                        + "img{max-width:100%;image-rendering:pixelated;border:1px solid #ccc}td,th{padding:2px 10px;text-align:left}"
                        + ".good{color:#070}.acceptable{color:#a60}.inadequate{color:#b00}figure{margin:1em 0}</style></head><body>\n")
                .append("<h1>SIM check</h1>\n");
        if (source != null) h.append("<p>").append(esc(source)).append("</p>\n");
        for (ChannelCheck c : checks) {
            String lv = c.verdict().level().label();
            h.append("<h2>Channel ").append(c.channel()).append(": <span class=\"").append(lv).append("\" id=\"verdict-c").append(c.channel())
                    .append("\">").append(lv).append("</span></h2>\n<ul>");
            for (String r : c.verdict().reasons()) h.append("<li>").append(esc(r)).append("</li>");
            if (c.verdict().reasons().isEmpty()) h.append("<li>every check passed</li>");
            for (String r : c.verdict().information()) h.append("<li>information: ").append(esc(r)).append("</li>");
            h.append("</ul>\n<table>");
            row(h, "Optics", c.optics().toString());
            row(h, "Noise model", c.noise().toString());
            if (c.frame() != null) row(h, "Checked SIM frame", "z " + (c.frame()[0] + 1) + ", t " + (c.frame()[1] + 1) + " (the estimation frame)");
            if (c.series() != null) row(h, "Every SIM frame", c.series().toString());
            if (c.intensity() != null) row(h, "Intensity profile", c.intensity().toString());
            row(h, "Motion and illumination", c.motion().toString());
            row(h, "MCNR", String.format(Locale.ROOT, "feature mean %.1f (%s)", c.mcnr().featureMean(), McnrScale.word(c.mcnr().featureMean())));
            if (c.recon() != null) row(h, "Result", c.recon().toString());
            h.append("</table>\n");
            for (Picture p : c.pictures()) {
                ByteArrayOutputStream png = new ByteArrayOutputStream();
                PngEncoder.write(p.rgb(), p.width(), p.height(), false, png);
                h.append("<figure><img alt=\"").append(esc(p.title())).append("\" src=\"data:image/png;base64,")
                        .append(Base64.getEncoder().encodeToString(png.toByteArray())).append("\"><figcaption>").append(esc(p.title()))
                        .append("</figcaption></figure>\n");
            }
        }
        return h.append("</body></html>\n").toString();
    }

    private static void row(StringBuilder h, String k, String v) {
        h.append("<tr><th>").append(esc(k)).append("</th><td>").append(esc(v)).append("</td></tr>");
    }
}
