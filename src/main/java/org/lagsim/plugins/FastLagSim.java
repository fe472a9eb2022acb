package org.lagsim.plugins;

import ij.IJ;
import ij.ImagePlus;
import ij.measure.Calibration;
import ij.plugin.PlugIn;
import org.lagsim.estimate.NoPatternFoundException;
import org.lagsim.ij.CommandDialog;
import org.lagsim.ij.IjProgress;
import org.lagsim.ij.IjReconstruction;
import org.lagsim.ij.LagSimSettings;
import org.lagsim.ij.MacroOptions;
import org.lagsim.io.TiffDescription;
import org.lagsim.layout.CameraLayout;
import org.lagsim.layout.CameraSplit;
import org.lagsim.layout.FileNameConventions;
import org.lagsim.layout.RawOrder;
import org.lagsim.optics.Lens;
import org.lagsim.optics.SlmMode;
import org.lagsim.batch.Sectioning;
import org.lagsim.recon.FilterSettings;

import java.util.Arrays;
import java.util.LinkedHashSet;
import java.util.Locale;
import java.util.Set;

/**
 * Plugins > LAG SIM > Fast LAG SIM: reconstructs the active image with defaults that adapt to the
 * data (raw order detected, Wiener parameter from the measured noise and modulation, Wiener out
 * with apodisation cutoff 2 and strength 1, background estimated). It asks only for what it
 * cannot infer: the lens when neither the title ("60x", "100x") nor the pixel size (108 or 65 nm)
 * tells, and the emission when the file name has no laser-line token (_488, _561, _640). When the
 * data hold no illumination pattern it says so and shows the widefield image instead (better than
 * nothing, and never an invented pattern).
 */
public final class FastLagSim implements PlugIn {
    static final String COMMAND = "Fast LAG SIM";
    static final Set<String> KEYS = new LinkedHashSet<>(Arrays.asList("lens", "na", "pixel", "immersion", "slm", "emission", "layout", "layout_gap"));

    @Override
    public void run(String arg) {
        Commands.guarded(COMMAND, () -> {
            ImagePlus imp = Commands.activeImage(null, COMMAND);
            LagSimSettings s = settingsFor(imp);
            if (s == null) return;
            IjProgress progress = new IjProgress(COMMAND);
            IjReconstruction.Outcome o;
            try {
                o = IjReconstruction.reconstruct(imp, s, true, null, false, Commands.gate(COMMAND, true), progress, progress);
            } catch (NoPatternFoundException e) {
                Commands.noPattern(COMMAND, e.getMessage(), "Fast LAG SIM shows the widefield image instead.");
                IjReconstruction.widefield(imp, e.getMessage()).show();
                return;
            }
            o.image.show();
            IJ.log(COMMAND + ": done, " + o.result.warnings().size() + " warning(s); the parameters are in Image > Show Info");
        });
    }

    /** Lens preset whose pixel size matches the calibration within 5 %, or null. */
    static Lens lensFromCalibration(Calibration cal) {
        if (!cal.scaled()) return null;
        double nm = cal.pixelWidth * TiffDescription.unitToNm(cal.getUnit());
        if (Double.isNaN(nm)) return null;
        for (Lens l : Lens.values())
            if (l != Lens.CUSTOM && Math.abs(nm - l.pixelNm()) < 0.05 * l.pixelNm()) return l;
        return null;
    }

    /** The settings for this image, asking what cannot be inferred; null when the user cancelled. */
    static LagSimSettings settingsFor(ImagePlus imp) {
        LagSimSettings saved = LagSimSettings.load();
        LagSimSettings s = saved.copy();
        String name = IjReconstruction.fileName(imp);
        Lens lens = FileNameConventions.lens(name);
        if (lens == null) lens = FileNameConventions.lens(imp.getTitle());
        if (lens == null) lens = lensFromCalibration(imp.getCalibration());
        String emission = IjReconstruction.emissionsFromName(imp);
        SlmMode mode = FileNameConventions.slmMode(name);
        s.mode = mode != null ? mode : SlmMode.SIM;
        s.rawOrder = RawOrder.DETECT;
        s.filters = FilterSettings.DEFAULT;
        // Defaults that adapt to the data: optical sectioning when the measured out-of-focus light calls for it.
        s.sectioning = Sectioning.AUTO;
        s.estimationSlice = 0;
        s.estimationFrame = 0;
        s.background = -1;
        s.alignment = "";
        // An Optosplit layout is never assumed from earlier runs: a single field cut in two would be nonsense.
        s.layout = CameraSplit.SINGLE;
        s.layoutGap = CameraLayout.FIND_GAP;
        MacroOptions m = MacroOptions.current();
        if (m != null || CommandDialog.isHeadless()) {
            if (m == null) m = new MacroOptions("");
            m.checkKnown(COMMAND, KEYS);
            if (m.has("lens")) lens = Lens.fromLabel(m.value("lens"));
            if (m.has("emission")) emission = m.value("emission");
            if (m.has("slm")) s.mode = SlmMode.fromLabel(m.value("slm"));
            if (m.has("na")) s.customNa = number(m, "na");
            if (m.has("pixel")) s.customPixelNm = number(m, "pixel");
            if (m.has("immersion")) s.immersion = org.lagsim.optics.Immersion.fromLabel(m.value("immersion"));
            if (m.has("layout")) s.layout = CameraSplit.parse(m.value("layout"));
            if (m.has("layout_gap")) s.layoutGap = (int) number(m, "layout_gap");
            if (lens == null)
                throw new IllegalArgumentException("cannot tell the lens of '" + imp.getTitle() + "' from its name or pixel size: add lens=[60X water], "
                        + "lens=[100X oil TIRF] or lens=Custom na=... pixel=... to the macro options");
            if (emission == null)
                throw new IllegalArgumentException("the file name of '" + imp.getTitle() + "' has no laser line (_488, _561, _640): add emission=525 "
                        + "(or one wavelength in nm per channel, emission=525,600) to the macro options");
        } else if (lens == null || emission == null) {
            CommandDialog d = new CommandDialog(COMMAND);
            d.message("Fast LAG SIM could not tell these from the image's name and calibration:");
            if (lens == null) {
                d.choice("Lens", Lens.labels(), saved.lens.label());
                d.number("NA (Custom lens only)", saved.customNa, 3, "");
                d.number("Pixel size at the sample (Custom lens only)", saved.customPixelNm, 1, "nm");
            }
            if (emission == null) d.string("Emission (nm, one per channel)", saved.emissions);
            SettingsFields.addLayout(d, saved);
            if (!d.show()) return null;
            if (lens == null) {
                lens = Lens.fromLabel(d.nextChoice());
                s.customNa = d.nextNumber();
                s.customPixelNm = d.nextNumber();
            }
            if (emission == null) emission = d.nextString();
            SettingsFields.readLayout(d, s);
            saved.layout = s.layout;
            saved.layoutGap = s.layoutGap;
            LagSimSettings.parseEmissions(emission);
            // Remember the answers as the next defaults (also of the LAG SIM dialog).
            saved.lens = lens;
            saved.customNa = s.customNa;
            saved.customPixelNm = s.customPixelNm;
            saved.emissions = emission;
            saved.save();
        }
        s.lens = lens;
        s.emissions = emission;
        LagSimSettings.parseEmissions(emission);
        return s;
    }

    private static double number(MacroOptions m, String key) {
        try {
            return Double.parseDouble(m.value(key).trim());
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(COMMAND + ": " + key + "=" + m.value(key) + " is not a number");
        }
    }
}
