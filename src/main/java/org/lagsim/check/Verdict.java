package org.lagsim.check;

import org.lagsim.estimate.OutOfFocusLight;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Locale;

/**
 * The summary of one channel: good, acceptable or inadequate, the worst level any check reached,
 * with one reason per check that lowered it (which check, which value, which threshold).
 */
public final class Verdict {
    /** Levels in increasing severity. */
    public enum Level {
        GOOD, ACCEPTABLE, INADEQUATE;

        public String label() { return name().toLowerCase(Locale.ROOT); }
    }

    private Level level = Level.GOOD;
    private final List<String> reasons = new ArrayList<>();
    private final List<String> information = new ArrayList<>();

    Verdict() {}

    void lower(Level to, String reason) {
        if (to.compareTo(level) > 0) level = to;
        if (to != Level.GOOD) reasons.add(reason);
    }

    public Level level() { return level; }
    public List<String> reasons() { return Collections.unmodifiableList(reasons); }
    /** Lines that inform without lowering the level (the out-of-focus light). */
    public List<String> information() { return Collections.unmodifiableList(information); }

    static Verdict of(ChannelCheck c) {
        Verdict v = new Verdict();
        if (c.patternProblem() != null) v.lower(Level.INADEQUATE, "pattern: " + c.patternProblem());
        FrameSeries fs = c.series();
        mcnr(v, c.mcnr().featureMean(), "feature MCNR");
        if (fs != null && fs.timeSeries()) mcnr(v, fs.medianMcnr(), "the median feature MCNR over the " + fs.count() + " time points");
        MotionCheck mo = c.motion();
        if (mo.flagged())
            v.lower(mo.maxShiftPx() > 2 * MotionCheck.FLAG_PX ? Level.INADEQUATE : Level.ACCEPTABLE, String.format(Locale.ROOT,
                    "motion: the sample moved %.2f px between angles and %.2f px between the phases of one angle (flagged above %.1f px): expect artefacts",
                    mo.maxAngleShiftPx(), mo.maxPhaseShiftPx(), MotionCheck.FLAG_PX));
        if (fs != null && fs.worstShiftPx() > MotionCheck.FLAG_PX)
            v.lower(fs.worstShiftPx() > 2 * MotionCheck.FLAG_PX ? Level.INADEQUATE : Level.ACCEPTABLE, String.format(Locale.ROOT,
                    "motion: %d of the %d SIM frames moved more than %.1f px, the most %.2f px at %s: expect artefacts there",
                    fs.flaggedFrames(), fs.count(), MotionCheck.FLAG_PX, fs.worstShiftPx(), FrameSeries.frameLabel(fs.worstShiftFrame())));
        IntensityProfile ip = c.intensity();
        if (ip != null) {
            double var = ip.frameVariation();
            if (var > IntensityProfile.VARIATION_GOOD)
                v.lower(var > IntensityProfile.VARIATION_LIMIT ? Level.INADEQUATE : Level.ACCEPTABLE, String.format(Locale.ROOT,
                        "intensity: the angles' phase-averaged means vary by %.0f %% within a SIM frame (above %.0f %%; %sdimmest angle at %.2f of the brightest)",
                        100 * var, 100 * (var > IntensityProfile.VARIATION_LIMIT ? IntensityProfile.VARIATION_LIMIT : IntensityProfile.VARIATION_GOOD),
                        ip.singleFrame() ? "" : String.format(Locale.ROOT, "decay %.2f %% per plane, ", 100 * ip.decayPerPlane()), min(ip.angleRatio())));
        }
        OutOfFocusLight oof = c.outOfFocus();
        if (oof != null) {
            String line = oof.describe();
            if (oof.measurable())
                line += oof.fraction() >= OutOfFocusLight.SECTIONING_THRESHOLD
                        ? String.format(Locale.ROOT, " (%.0f %% or more): optical sectioning (RL in + Wiener out with OTF attenuation) removes it; "
                                + "--sectioning auto and Fast LAG SIM turn it on", 100 * OutOfFocusLight.SECTIONING_THRESHOLD)
                        : String.format(Locale.ROOT, " (below %.0f %%): no optical sectioning needed", 100 * OutOfFocusLight.SECTIONING_THRESHOLD);
            v.information.add(line);
        }
        ReconCheck r = c.recon();
        if (r != null) {
            if (r.mmr() < ReconCheck.MMR_INADEQUATE)
                v.lower(Level.INADEQUATE, String.format(Locale.ROOT, "result: max-to-min ratio %.1f is below %.0f: mostly reconstructed noise and ringing", r.mmr(), ReconCheck.MMR_INADEQUATE));
            else if (r.mmr() < ReconCheck.MMR_LOW)
                v.lower(Level.ACCEPTABLE, String.format(Locale.ROOT, "result: max-to-min ratio %.1f is below %.0f (low): raise the Wiener parameter or check the data", r.mmr(), ReconCheck.MMR_LOW));
            if (!r.artefactSpots().isEmpty())
                v.lower(Level.INADEQUATE, String.format(Locale.ROOT,
                        "result: %d artefact spot(s) at multiples of the pattern frequency stand %.0fx or more above the spectrum: the result has a periodic artefact; check the parameters",
                        r.artefactSpots().size(), ReconCheck.SPOT_RATIO));
        }
        return v;
    }

    private static void mcnr(Verdict v, double m, String what) {
        if (m < McnrScale.INADEQUATE)
            v.lower(Level.INADEQUATE, String.format(Locale.ROOT, "modulation: %s %.1f is below %.1f (inadequate): the pattern is lost in the noise", what, m, McnrScale.INADEQUATE));
        else if (m < McnrScale.ADEQUATE)
            v.lower(Level.ACCEPTABLE, String.format(Locale.ROOT, "modulation: %s %.1f is below %.1f (low): expect noise and weak resolution gain", what, m, McnrScale.ADEQUATE));
    }

    private static double min(double[] a) {
        double m = Double.POSITIVE_INFINITY;
        for (double x : a) m = Math.min(m, x);
        return m;
    }
}
