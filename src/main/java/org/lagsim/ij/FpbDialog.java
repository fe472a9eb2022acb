package org.lagsim.ij;

import ij.ImagePlus;
import ij.Macro;
import ij.gui.GenericDialog;
import org.lagsim.fpb.FpbSettings;
import org.lagsim.fpb.Projection;
import org.lagsim.fpb.ViewerChoice;

import java.awt.HeadlessException;
import java.io.File;
import java.util.ArrayList;
import java.util.HashSet;
import java.util.List;
import java.util.Locale;
import java.util.Set;

/**
 * The FPBioimage Helper's dialog and its macro keys. Each label's first word is unique, so the macro key
 * (that word, lowercased) is the same whether ImageJ's dialog or {@link #fromMacroOptions} reads it.
 */
public final class FpbDialog {

    public static final String TITLE = "FPBioimage Helper";

    static final String NAME = "Name (folder and file prefix)";
    static final String OUTPUT = "Output folder";
    static final String SIZE = "Size limit (pixels per axis)";
    static final String TIME = "Time point";
    static final String ALPHA = "Alpha from brightest channel";
    static final String PROJECTION = "Projection";
    static final String OPACITY = "Opacity (0-8)";
    static final String INTENSITY = "Intensity (0-2.5)";
    static final String CUTOFF = "Cutoff (0-1)";
    static final String VIEWER = "Viewer";
    static final String ADDRESS = "Address of FPBioimage v4";
    static final String OVERWRITE = "Overwrite an earlier export";

    private static final String[] LABELS = {NAME, OUTPUT, SIZE, TIME, ALPHA, PROJECTION, OPACITY, INTENSITY, CUTOFF,
        VIEWER, ADDRESS, OVERWRITE};

    private FpbDialog() {
    }

    /** The macro key of a label: its first word, lowercased. */
    public static String key(String label) {
        int space = label.indexOf(' ');
        return (space < 0 ? label : label.substring(0, space)).toLowerCase(Locale.ROOT);
    }

    /** Every macro key the command understands. */
    public static List<String> keys() {
        List<String> out = new ArrayList<>();
        for (String l : LABELS) {
            out.add(key(l));
        }
        return out;
    }

    /** Defaults for {@code imp}: its short title as the name, its folder (or the home folder) as output. */
    public static FpbSettings defaults(ImagePlus imp) {
        String folder = System.getProperty("user.home");
        if (imp != null && imp.getOriginalFileInfo() != null && imp.getOriginalFileInfo().directory != null
            && !imp.getOriginalFileInfo().directory.isEmpty()) {
            folder = imp.getOriginalFileInfo().directory;
        }
        String name = imp == null ? "volume" : imp.getShortTitle();
        return FpbSettings.builder().name(name.trim().isEmpty() ? "volume" : name)
            .outputFolder(new File(folder).getAbsolutePath()).build();
    }

    /**
     * Shows the dialog, or reads the macro options when there is no display; null when the user cancels.
     */
    public static FpbSettings ask(ImagePlus imp) {
        FpbSettings d = defaults(imp);
        GenericDialog gd;
        try {
            gd = new GenericDialog(TITLE);
        } catch (HeadlessException e) {
            String options = Macro.getOptions();
            if (options == null) {
                throw new IllegalArgumentException("No display and no macro options: run the command from a macro, e.g. "
                    + "run(\"FPBioimage Helper\", \"name=cells output=/data/web\");");
            }
            return fromMacroOptions(options, imp);
        }
        gd.addStringField(NAME, d.name(), 24);
        gd.addStringField(OUTPUT, d.outputFolder(), 36);
        gd.addNumericField(SIZE, d.sizeLimit(), 0);
        if (imp.getNFrames() > 1) {
            gd.addNumericField(TIME, Math.max(1, imp.getT()), 0);
        }
        gd.addCheckbox(ALPHA, d.alpha());
        gd.addChoice(PROJECTION, Projection.labels(), d.projection().label());
        gd.addNumericField(OPACITY, d.opacity(), 2);
        gd.addNumericField(INTENSITY, d.intensity(), 2);
        gd.addNumericField(CUTOFF, d.cutoff(), 3);
        gd.addChoice(VIEWER, ViewerChoice.labels(), d.viewer().label());
        gd.addStringField(ADDRESS, d.fpbioimageAddress(), 36);
        gd.addCheckbox(OVERWRITE, d.overwrite());
        gd.addMessage("Output: <output folder>/<name>/ with index.html; publish that folder on any static web host.");
        gd.showDialog();
        if (gd.wasCanceled()) {
            return null;
        }
        FpbSettings.Builder b = d.toBuilder();
        b.name(gd.getNextString()).outputFolder(gd.getNextString()).sizeLimit(whole(SIZE, gd.getNextNumber()));
        if (imp.getNFrames() > 1) {
            b.timePoint(whole(TIME, gd.getNextNumber()));
        }
        b.alpha(gd.getNextBoolean()).projection(Projection.fromLabel(gd.getNextChoice()))
            .opacity(gd.getNextNumber()).intensity(gd.getNextNumber()).cutoff(gd.getNextNumber())
            .viewer(ViewerChoice.fromLabel(gd.getNextChoice())).fpbioimageAddress(gd.getNextString())
            .overwrite(gd.getNextBoolean());
        return b.build();
    }

    /**
     * Settings from a macro options string such as {@code "name=cells output=[/data/web pages] size=256 alpha"};
     * absent keys keep the defaults of {@link #defaults}, unknown keys are refused so typos do not pass silently.
     */
    public static FpbSettings fromMacroOptions(String options, ImagePlus imp) {
        String o = options == null ? "" : options;
        List<String> unknown = new ArrayList<>();
        Set<String> known = new HashSet<>(keys());
        Set<String> present = new HashSet<>();
        for (String k : tokenKeys(o)) {
            if (known.contains(k)) {
                present.add(k);
            } else {
                unknown.add(k);
            }
        }
        if (!unknown.isEmpty()) {
            throw new IllegalArgumentException("Unknown macro key" + (unknown.size() == 1 ? " " : "s ") + unknown
                + " for " + TITLE + ": the keys are " + keys() + ".");
        }
        FpbSettings d = defaults(imp);
        FpbSettings.Builder b = d.toBuilder();
        b.name(Macro.getValue(o, key(NAME), d.name()));
        b.outputFolder(Macro.getValue(o, key(OUTPUT), d.outputFolder()));
        b.sizeLimit(whole(SIZE, number(o, SIZE, d.sizeLimit())));
        b.timePoint(whole(TIME, number(o, TIME, imp == null ? 1 : Math.max(1, imp.getT()))));
        b.alpha(present.contains(key(ALPHA)));
        b.projection(Projection.fromLabel(Macro.getValue(o, key(PROJECTION), d.projection().label())));
        b.opacity(number(o, OPACITY, d.opacity()));
        b.intensity(number(o, INTENSITY, d.intensity()));
        b.cutoff(number(o, CUTOFF, d.cutoff()));
        b.viewer(ViewerChoice.fromLabel(Macro.getValue(o, key(VIEWER), d.viewer().label())));
        b.fpbioimageAddress(Macro.getValue(o, key(ADDRESS), d.fpbioimageAddress()));
        b.overwrite(present.contains(key(OVERWRITE)));
        return b.build();
    }

    private static double number(String options, String label, double dflt) {
        String v = Macro.getValue(options, key(label), null);
        if (v == null) {
            return dflt;
        }
        try {
            return Double.parseDouble(v.trim());
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(key(label) + "=" + v + " is not a number: give e.g. " + key(label) + "=" + dflt + ".");
        }
    }

    private static int whole(String label, double v) {
        if (v != Math.rint(v) || Double.isNaN(v)) {
            throw new IllegalArgumentException(label + " " + v + " is not a whole number.");
        }
        return (int) v;
    }

    /** Keys in an options string, skipping bracketed values (which may contain spaces and '='). */
    static List<String> tokenKeys(String options) {
        List<String> out = new ArrayList<>();
        int i = 0;
        int n = options.length();
        while (i < n) {
            while (i < n && options.charAt(i) == ' ') {
                i++;
            }
            int start = i;
            while (i < n && options.charAt(i) != ' ' && options.charAt(i) != '=') {
                i++;
            }
            if (i > start) {
                out.add(options.substring(start, i).toLowerCase(Locale.ROOT));
            }
            if (i < n && options.charAt(i) == '=') {
                i++;
                if (i < n && options.charAt(i) == '[') {
                    int close = options.indexOf(']', i);
                    i = close < 0 ? n : close + 1;
                } else {
                    while (i < n && options.charAt(i) != ' ') {
                        i++;
                    }
                }
            }
        }
        return out;
    }
}
