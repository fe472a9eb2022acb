package org.lagsim.plugins;

import ij.Macro;
import org.lagsim.batch.Sectioning;
import org.lagsim.ij.CommandDialog;
import org.lagsim.ij.LagSimSettings;
import org.lagsim.layout.CameraLayout;
import org.lagsim.layout.CameraSplit;
import org.lagsim.layout.RawOrder;
import org.lagsim.optics.Immersion;
import org.lagsim.optics.Lens;
import org.lagsim.optics.SlmMode;
import org.lagsim.recon.FilterScheme;
import org.lagsim.recon.FilterSettings;

/**
 * The dialog fields shared by the Parameter chooser and the LAG SIM dialog, so both use the same
 * labels and macro keys: optics (lens, na, pixel, immersion, slm, emission, raw, layout, layout_gap, background) and filters (filter, wiener,
 * apodisation_cutoff, apodisation_strength, rl_steps, otf_attenuation, attenuation_strength,
 * attenuation_fwhm). Add and read them in the same order.
 */
final class SettingsFields {
    private SettingsFields() {}

    static final String[] SLM_LABELS = {SlmMode.SIM.label(), SlmMode.TIRF_SIM.label()};

    static void addOptics(CommandDialog d, LagSimSettings s, String emissionDefault) {
        d.choice("Lens", Lens.labels(), s.lens.label());
        d.number("NA (Custom lens only)", s.customNa, 3, "");
        d.number("Pixel size at the sample (Custom lens only)", s.customPixelNm, 1, "nm");
        d.choice("Immersion (Custom lens only; the NA must not exceed its index)", Immersion.labels(), s.immersion.label());
        d.choice("SLM mode", SLM_LABELS, s.mode.label());
        d.string("Emission (nm, one per channel)", emissionDefault != null ? emissionDefault : s.emissions);
        d.choice("Raw order", RawOrder.labels(), s.rawOrder.label());
        addLayout(d, s);
        d.number("Background (camera offset, -1 = estimate)", s.background, 1, "ADU");
    }

    static void readOptics(CommandDialog d, LagSimSettings s) {
        s.lens = Lens.fromLabel(d.nextChoice());
        s.customNa = d.nextNumber();
        s.customPixelNm = d.nextNumber();
        s.immersion = Immersion.fromLabel(d.nextChoice());
        s.mode = SlmMode.fromLabel(d.nextChoice());
        s.emissions = d.nextString();
        LagSimSettings.parseEmissions(s.emissions);
        s.rawOrder = RawOrder.parse(d.nextChoice());
        readLayout(d, s);
        s.background = d.nextNumber();
    }

    /** The camera layout: single, or an Optosplit's parts side by side, each a channel; and the gap between the parts. */
    static void addLayout(CommandDialog d, LagSimSettings s) {
        // A macro that does not name a layout reads single fields: an Optosplit cut left over from an earlier run would halve them.
        boolean macro = CommandDialog.isHeadless() || Macro.getOptions() != null;
        d.choice("Layout (camera: one channel per Optosplit part)", CameraSplit.labels(), macro ? CameraSplit.SINGLE.label() : s.layout.label());
        d.number("Layout_gap (px between parts, -1 = find the dark gap)", macro ? CameraLayout.FIND_GAP : s.layoutGap, 0, "px");
    }

    static void readLayout(CommandDialog d, LagSimSettings s) {
        s.layout = CameraSplit.parse(d.nextChoice());
        double gap = d.nextNumber();
        if (gap != Math.rint(gap) || gap < -1) throw new IllegalArgumentException("layout gap " + gap + " must be a whole number of px, or -1 to find the dark gap");
        s.layoutGap = (int) gap;
    }

    static void addFilters(CommandDialog d, FilterSettings f) {
        d.choice("Filter scheme", FilterScheme.labels(), f.scheme().label());
        d.number("Wiener parameter", f.wienerParameter(), 3, "");
        d.number("Apodisation_cutoff", f.apoCutoff(), 2, "(1 = widefield, 2 = doubling)");
        d.number("Apodisation_strength", f.apoStrength(), 2, "");
        d.number("RL_steps", f.rlSteps(), 0, "");
        d.checkbox("OTF_attenuation (optical sectioning)", f.attenuation());
        d.number("Attenuation_strength", f.attStrength(), 4, "(0..1)");
        d.number("Attenuation_FWHM", f.attFwhm(), 2, "1/um");
    }

    /**
     * The optical-sectioning choice, after the filters. A macro that does not name it but names a
     * filter scheme or OTF attenuation chose its filters itself: it gets off, so recorded macros keep
     * their results; without either it gets auto, as the command line does.
     */
    static void addSectioning(CommandDialog d, LagSimSettings s) {
        String options = Macro.getOptions();
        String def = s.sectioning.key();
        if (options != null || CommandDialog.isHeadless()) {
            String o = options == null ? "" : " " + options.toLowerCase(java.util.Locale.ROOT);
            def = o.contains(" filter=") || o.contains(" otf_attenuation") ? Sectioning.OFF.key() : Sectioning.AUTO.key();
        }
        d.choice("Sectioning (optical sectioning; auto = on when the out-of-focus light measured on the estimation frame is "
                + Math.round(100 * org.lagsim.estimate.OutOfFocusLight.SECTIONING_THRESHOLD) + " % or more)", Sectioning.keys(), def);
    }

    static Sectioning readSectioning(CommandDialog d) { return Sectioning.parse(d.nextChoice()); }

    static FilterSettings readFilters(CommandDialog d) {
        FilterScheme scheme = FilterScheme.parse(d.nextChoice());
        double w = d.nextNumber(), ac = d.nextNumber(), as = d.nextNumber();
        double steps = d.nextNumber();
        boolean att = d.nextBoolean();
        double strength = d.nextNumber(), fwhm = d.nextNumber();
        if (steps != Math.rint(steps)) throw new IllegalArgumentException("RL steps " + steps + " must be a whole number, e.g. 5");
        return FilterSettings.builder().scheme(scheme).wienerParameter(w).apoCutoff(ac).apoStrength(as).rlSteps((int) steps)
                .attenuation(att).attStrength(strength).attFwhm(fwhm).build();
    }
}
