package org.lagsim.batch;

import org.lagsim.model.IlluminationParameters;
import org.lagsim.optics.Optics;
import org.lagsim.recon.ReconstructionPlan;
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
    public Decision decide(FilterSettings base, OutOfFocusLight measured) { return decide(base, measured, null, null); }

    /**
     * As {@link #decide(FilterSettings, OutOfFocusLight)}; with the optics and the pattern, auto also
     * stays off when OTF attenuation could not remove the light it measured: a pattern near the
     * cutoff leaves the notched low frequencies to shifted bands too weak to supply them
     * ({@link ReconstructionPlan#attenuationOverlap} below {@link ReconstructionPlan#MIN_ATTENUATION_OVERLAP}),
     * and sectioning would then cost RL in's noise for little haze removed.
     */
    public Decision decide(FilterSettings base, OutOfFocusLight measured, Optics optics, IlluminationParameters params) {
        String what = measured == null ? "out-of-focus light not measured" : measured.describe();
        boolean wanted = this == AUTO && measured != null && measured.measurable() && measured.fraction() >= OutOfFocusLight.SECTIONING_THRESHOLD;
        double overlap = wanted && optics != null && params != null
                ? ReconstructionPlan.attenuationOverlap(optics, params, sectioned(base)) : Double.NaN;
        boolean noOverlap = overlap < ReconstructionPlan.MIN_ATTENUATION_OVERLAP;
        boolean on = this == ON || wanted && !noOverlap;
        FilterSettings f = on ? sectioned(base) : base;
        String how;
        if (on) {
            how = String.format(Locale.ROOT, "optical sectioning on (%s, attenuation %s / %s 1/um)%s", f.scheme().label(),
                    trim(f.attStrength()), trim(f.attFwhm()), this == ON ? ", as chosen" : "");
        } else if (noOverlap) {
            how = String.format(Locale.ROOT, "optical sectioning off: with this pattern the shifted bands carry only %.0f %% of the "
                    + "frequencies OTF attenuation would remove, so it could take out little of that light (auto needs %.0f %%); "
                    + "choose sectioning on to try it anyway", 100 * overlap, 100 * ReconstructionPlan.MIN_ATTENUATION_OVERLAP);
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
