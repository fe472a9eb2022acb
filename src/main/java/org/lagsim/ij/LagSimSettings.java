package org.lagsim.ij;

import ij.Prefs;
import org.lagsim.batch.ReconstructionRequest;
import org.lagsim.batch.Sectioning;
import org.lagsim.layout.CameraLayout;
import org.lagsim.layout.CameraSplit;
import org.lagsim.layout.RawOrder;
import org.lagsim.optics.Immersion;
import org.lagsim.optics.Lens;
import org.lagsim.optics.Optics;
import org.lagsim.optics.SlmMode;
import org.lagsim.recon.FilterScheme;
import org.lagsim.recon.FilterSettings;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * The last-used LAG SIM settings, in one place: the Parameter chooser and the LAG SIM dialog read
 * their defaults here and write back what the user chose, so a good parameter set found by
 * testing becomes the default of the full reconstruction. Stored in ImageJ's preferences
 * (IJ_Prefs.txt) under keys "lagsim.*"; save() writes the file at once, because ImageJ run with
 * -batch exits without saving preferences.
 */
public final class LagSimSettings {
    private static final String P = "lagsim.";

    public Lens lens = Lens.TIRF_100X;
    public double customNa = 1.49;
    public double customPixelNm = 65;
    public Immersion immersion = Immersion.OIL;
    public SlmMode mode = SlmMode.SIM;
    public String emissions = "525";
    public RawOrder rawOrder = RawOrder.PHASES_FASTEST;
    public FilterSettings filters = FilterSettings.DEFAULT;
    /** Optical sectioning: auto (on when the measured out-of-focus light is above the threshold), on, or off (the filters as given). */
    public Sectioning sectioning = Sectioning.AUTO;
    public int estimationSlice = 0;
    public int estimationFrame = 0;
    public double background = -1;
    public String inputFolder = "";
    public String outputFolder = "";
    /** How the camera frame holds the channels, and the gap between parts (px; -1 = find the dark gap). */
    public CameraSplit layout = CameraSplit.SINGLE;
    public int layoutGap = CameraLayout.FIND_GAP;
    /** The alignment.json applied to the result, or empty. */
    public String alignment = "";

    /** Settings for a custom lens with these optics (one emission), camera offset and filters; the rest as by default. */
    public static LagSimSettings custom(Optics optics, double background, FilterSettings filters) {
        LagSimSettings s = new LagSimSettings();
        s.lens = Lens.CUSTOM;
        s.customNa = optics.na();
        s.customPixelNm = optics.pixelNm();
        s.emissions = String.valueOf(optics.emissionNm());
        s.background = background;
        s.filters = filters;
        return s;
    }

    /** An independent copy (settings are mutable). */
    public LagSimSettings copy() {
        LagSimSettings c = new LagSimSettings();
        c.lens = lens;
        c.customNa = customNa;
        c.customPixelNm = customPixelNm;
        c.immersion = immersion;
        c.mode = mode;
        c.emissions = emissions;
        c.rawOrder = rawOrder;
        c.filters = filters;
        c.sectioning = sectioning;
        c.estimationSlice = estimationSlice;
        c.estimationFrame = estimationFrame;
        c.background = background;
        c.inputFolder = inputFolder;
        c.outputFolder = outputFolder;
        c.layout = layout;
        c.layoutGap = layoutGap;
        c.alignment = alignment;
        return c;
    }

    /** The saved settings, or the defaults for any value not saved yet; a bad value is logged and reset alone. */
    public static LagSimSettings load() {
        return load(ij.IJ::log);
    }

    /**
     * @param log receives one line per saved value that could not be used (edited by hand, written
     *     by another version): that value alone falls back to its default
     */
    public static LagSimSettings load(java.util.function.Consumer<String> log) {
        Saved v = new Saved(log);
        LagSimSettings s = new LagSimSettings();
        s.lens = v.get("lens", s.lens, Lens::fromLabel);
        s.mode = v.get("slm", s.mode, SlmMode::fromLabel);
        s.rawOrder = v.get("raw", s.rawOrder, RawOrder::parse);
        s.layout = v.get("layout", s.layout, CameraSplit::parse);
        s.layoutGap = v.get("layout_gap", CameraLayout.FIND_GAP, t -> (int) range(Math.round(Double.parseDouble(t)), CameraLayout.FIND_GAP, 1e6, "layout gap"));
        s.alignment = v.get("alignment", "", t -> t);
        s.immersion = v.get("immersion", s.immersion, Immersion::fromLabel);
        s.customNa = v.get("na", s.customNa, t -> range(Double.parseDouble(t), 0.1, 1.78, "NA"));
        s.customPixelNm = v.get("pixel", s.customPixelNm, t -> range(Double.parseDouble(t), 5, 2000, "pixel size"));
        s.emissions = v.get("emission", s.emissions, t -> {
            parseEmissions(t);
            return t;
        });
        s.estimationSlice = v.get("estimation_slice", 0, t -> (int) range(Integer.parseInt(t.trim()), 0, Integer.MAX_VALUE, "estimation slice"));
        s.estimationFrame = v.get("estimation_frame", 0, t -> (int) range(Integer.parseInt(t.trim()), 0, Integer.MAX_VALUE, "estimation frame"));
        s.background = v.get("background", -1.0, t -> range(Double.parseDouble(t), -1, 1e9, "background"));
        s.sectioning = v.get("sectioning", s.sectioning, Sectioning::parse);
        s.inputFolder = v.get("input", "", t -> t);
        s.outputFolder = v.get("output", "", t -> t);
        // Filter values one at a time, so a bad one (or a bad combination) resets only itself.
        FilterSettings.Builder b = FilterSettings.DEFAULT.toBuilder();
        v.filter(b, "filter", t -> b.scheme(FilterScheme.parse(t)), () -> b.scheme(FilterSettings.DEFAULT.scheme()));
        v.filter(b, "wiener", t -> b.wienerParameter(Double.parseDouble(t)), () -> b.wienerParameter(FilterSettings.DEFAULT.wienerParameter()));
        v.filter(b, "apodisation_cutoff", t -> b.apoCutoff(Double.parseDouble(t)), () -> b.apoCutoff(FilterSettings.DEFAULT.apoCutoff()));
        v.filter(b, "apodisation_strength", t -> b.apoStrength(Double.parseDouble(t)), () -> b.apoStrength(FilterSettings.DEFAULT.apoStrength()));
        v.filter(b, "rl_steps", t -> b.rlSteps((int) Math.round(Double.parseDouble(t))), () -> b.rlSteps(FilterSettings.DEFAULT.rlSteps()));
        v.filter(b, "otf_attenuation", t -> b.attenuation(bool(t)), () -> b.attenuation(FilterSettings.DEFAULT.attenuation()));
        v.filter(b, "attenuation_strength", t -> b.attStrength(Double.parseDouble(t)), () -> b.attStrength(FilterSettings.DEFAULT.attStrength()));
        v.filter(b, "attenuation_fwhm", t -> b.attFwhm(Double.parseDouble(t)), () -> b.attFwhm(FilterSettings.DEFAULT.attFwhm()));
        s.filters = b.build();
        return s;
    }

    private static double range(double x, double lo, double hi, String what) {
        if (!(x >= lo && x <= hi)) throw new IllegalArgumentException(what + " " + x + " is outside " + lo + ".." + hi);
        return x;
    }

    private static boolean bool(String t) {
        String l = t.trim().toLowerCase(Locale.ROOT);
        if (l.equals("true")) return true;
        if (l.equals("false")) return false;
        throw new IllegalArgumentException("'" + t + "' is neither true nor false");
    }

    /** Reads saved values one by one, logging and skipping those that cannot be used. */
    private static final class Saved {
        interface Parse<T> {
            T parse(String text);
        }

        final java.util.function.Consumer<String> log;

        Saved(java.util.function.Consumer<String> log) { this.log = log; }

        <T> T get(String key, T def, Parse<T> parse) {
            String text = Prefs.get(P + key, null);
            if (text == null) return def;
            try {
                return parse.parse(text);
            } catch (IllegalArgumentException e) {
                reset(key, text, e, def);
                return def;
            }
        }

        void filter(FilterSettings.Builder b, String key, java.util.function.Consumer<String> set, Runnable undo) {
            String text = Prefs.get(P + key, null);
            if (text == null) return;
            try {
                set.accept(text);
                b.build();
            } catch (IllegalArgumentException e) {
                undo.run();
                reset(key, text, e, "the default");
            }
        }

        private void reset(String key, String text, IllegalArgumentException e, Object def) {
            log.accept("LAG SIM: the saved setting " + P + key + "=" + text + " cannot be used (" + e.getMessage()
                    + "): using " + describe(def) + " instead; the other settings are kept");
        }

        private static String describe(Object d) {
            if (d instanceof Lens) return ((Lens) d).label();
            if (d instanceof SlmMode) return ((SlmMode) d).label();
            if (d instanceof RawOrder) return ((RawOrder) d).label();
            if (d instanceof Immersion) return ((Immersion) d).label();
            if (d instanceof CameraSplit) return ((CameraSplit) d).label();
            if (d instanceof String && ((String) d).isEmpty()) return "an empty value";
            return String.valueOf(d);
        }
    }

    /** Stores every value and writes the preferences file. */
    public void save() {
        Prefs.set(P + "lens", lens.label());
        Prefs.set(P + "na", customNa);
        Prefs.set(P + "pixel", customPixelNm);
        Prefs.set(P + "immersion", immersion.label());
        Prefs.set(P + "slm", mode.label());
        Prefs.set(P + "emission", emissions);
        Prefs.set(P + "raw", rawOrder.label());
        Prefs.set(P + "filter", filters.scheme().label());
        Prefs.set(P + "wiener", filters.wienerParameter());
        Prefs.set(P + "apodisation_cutoff", filters.apoCutoff());
        Prefs.set(P + "apodisation_strength", filters.apoStrength());
        Prefs.set(P + "rl_steps", filters.rlSteps());
        Prefs.set(P + "otf_attenuation", filters.attenuation());
        Prefs.set(P + "attenuation_strength", filters.attStrength());
        Prefs.set(P + "attenuation_fwhm", filters.attFwhm());
        Prefs.set(P + "sectioning", sectioning.key());
        Prefs.set(P + "estimation_slice", estimationSlice);
        Prefs.set(P + "estimation_frame", estimationFrame);
        Prefs.set(P + "background", background);
        Prefs.set(P + "input", inputFolder);
        Prefs.set(P + "output", outputFolder);
        Prefs.set(P + "layout", layout.label());
        Prefs.set(P + "layout_gap", layoutGap);
        Prefs.set(P + "alignment", alignment);
        Prefs.savePreferences();
    }

    public CameraLayout cameraLayout() { return CameraLayout.of(layout, layoutGap); }

    /** NA and pixel size of the chosen lens, or the custom ones. */
    public Optics optics(double emissionNm) {
        if (lens != Lens.CUSTOM) return lens.optics(emissionNm);
        immersion.check(customNa);
        return new Optics(customNa, emissionNm, customPixelNm);
    }

    /** Parses "525" or "525, 600" (nm, one per channel; a single value serves every channel). */
    public static List<Double> parseEmissions(String text) {
        List<Double> out = new ArrayList<>();
        for (String part : text.split("[,;\\s]+")) {
            if (part.isEmpty()) continue;
            try {
                out.add(Double.parseDouble(part));
            } catch (NumberFormatException e) {
                throw new IllegalArgumentException("emission '" + text + "' is not a list of wavelengths in nm: write e.g. 525 or 525,600 (one per channel)");
            }
        }
        if (out.isEmpty()) throw new IllegalArgumentException("give the emission wavelength in nm (e.g. 525), or one per channel (525,600)");
        return out;
    }

    /** Formats wavelengths as the emission field shows them. */
    public static String formatEmissions(List<Double> nm) {
        StringBuilder s = new StringBuilder();
        for (double v : nm) s.append(s.length() == 0 ? "" : ",").append(v == Math.rint(v) ? String.valueOf((long) v) : String.valueOf(v));
        return s.toString();
    }

    /**
     * The reconstruction request for an image with the given number of channels.
     * @throws IllegalArgumentException when the emission list does not fit the channels
     */
    public ReconstructionRequest request(int channels, boolean adaptiveWiener) {
        return request(channels, adaptiveWiener, sectioning);
    }

    /** The request with this sectioning choice (the Parameter chooser and SIM check use the filters as given: off). */
    public ReconstructionRequest request(int channels, boolean adaptiveWiener, Sectioning sectioning) {
        List<Double> em = parseEmissions(emissions);
        if (em.size() != 1 && em.size() != channels)
            throw new IllegalArgumentException(String.format(Locale.ROOT,
                    "%d emission wavelength(s) given (%s) for %d channel(s): give one per channel, or one for all", em.size(), emissions, channels));
        List<Optics> optics = new ArrayList<>();
        for (int c = 0; c < channels; c++) optics.add(optics(em.get(Math.min(c, em.size() - 1))));
        return new ReconstructionRequest(optics, lens, mode, filters, adaptiveWiener, estimationSlice, estimationFrame, background, 0, sectioning);
    }
}
