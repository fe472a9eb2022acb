package org.lagsim.batch;

import org.lagsim.estimate.OutOfFocusLight;
import org.lagsim.recon.FilterScheme;
import org.lagsim.recon.FilterSettings;

import java.util.Locale;

/**
 * The optical-sectioning choice: off (the filter settings as given), on (RL in + Wiener out with OTF
 * attenuation, the given attenuation strength and FWHM), or auto: on when the measured out-of-focus
 * light ({@link OutOfFocusLight}) is at least {@link OutOfFocusLight#SECTIONING_THRESHOLD}, off when it is below or cannot be
 * measured (TIRF-SIM). The threshold comes from the calibration in docs/filters.md ("Measuring
 * out-of-focus light"): the 54 thin samples there (seeds, sizes, objects, photons, instrument faults,
 * both lenses) read at most 0.042.
 */
public enum Sectioning {
    OFF("off"), ON("on"), AUTO("auto");


    private final String key;

    Sectioning(String key) { this.key = key; }

    public String key() { return key; }

    public static String[] keys() { return new String[] {"auto", "on", "off"}; }

    public static Sectioning parse(String s) {
        String t = s.trim().toLowerCase(Locale.ROOT);
        for (Sectioning v : values()) if (v.key.equals(t)) return v;
        throw new IllegalArgumentException("unknown sectioning choice '" + s + "': use auto, on or off");
    }

    /** The filter settings with optical sectioning: RL in + Wiener out and OTF attenuation, the rest of base kept. */
    public static FilterSettings sectioned(FilterSettings base) {
        return base.toBuilder().scheme(FilterScheme.RL_WIENER).attenuation(true).build();
    }

    /** What was decided for one channel, and the line that says so. */
    public static final class Decision {
        public final FilterSettings filters;
        public final boolean on;
        public final OutOfFocusLight measured;
        public final String message;

        Decision(FilterSettings filters, boolean on, OutOfFocusLight measured, String message) {
            this.filters = filters;
            this.on = on;
            this.measured = measured;
            this.message = message;
        }
    }

    /**
     * Applies this choice to base with the measurement (which may be null when it was not made).
     * Off returns base itself, so a run with sectioning off is the run without this step.
     */
    public Decision decide(FilterSettings base, OutOfFocusLight measured) {
        String what = measured == null ? "out-of-focus light not measured" : measured.describe();
        boolean on = this == ON || (this == AUTO && measured != null && measured.measurable() && measured.fraction() >= OutOfFocusLight.SECTIONING_THRESHOLD);
        FilterSettings f = on ? sectioned(base) : base;
        String how;
        if (on) {
            how = String.format(Locale.ROOT, "optical sectioning on (%s, attenuation %s / %s 1/um)%s", f.scheme().label(),
                    trim(f.attStrength()), trim(f.attFwhm()), this == ON ? ", as chosen" : "");
        } else if (this == AUTO) {
            how = String.format(Locale.ROOT, "optical sectioning off (auto turns it on from %.0f %%)", 100 * OutOfFocusLight.SECTIONING_THRESHOLD);
        } else {
            how = "optical sectioning as chosen (" + base.scheme().label() + (base.attenuation() ? " with OTF attenuation)" : ", no OTF attenuation)");
        }
        return new Decision(f, on, measured, what + ": " + how);
    }

    private static String trim(double v) {
        String s = String.format(Locale.ROOT, "%.4f", v);
        return s.replaceAll("0+$", "").replaceAll("\\.$", "");
    }
}
