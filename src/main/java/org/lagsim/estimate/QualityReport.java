package org.lagsim.estimate;

import org.lagsim.model.AngleParameters;
import org.lagsim.model.IlluminationParameters;
import org.lagsim.optics.Lens;
import org.lagsim.optics.Optics;
import org.lagsim.optics.ResolutionTable;
import org.lagsim.optics.SlmMode;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Locale;

/**
 * Feedback on the pattern found in one channel (thesis 2.5.2): per angle the modulation, period,
 * direction and the resolution gain 1 + |k| / cutoff it implies, compared with the gain expected for
 * the lens, emission and SLM mode (thesis Table 2.1). Warns when they differ by more than 5 % (the
 * pattern was probably not found, or the lens/mode/emission is set wrongly) and when the modulation
 * is below 0.5 (the reconstruction will be noisy or show artefacts). Given the estimator's result it
 * also says per angle whether the pattern was found (and why not), shows the detection scores, and
 * lists the choices the estimator made.
 */
public final class QualityReport {
    public static final double GAIN_TOLERANCE = 0.05;
    public static final double MIN_MODULATION = 0.5;

    /** Figures for one angle. */
    public static final class Angle {
        public final double kxPerPx, kyPerPx, kPerUm, angleDeg, periodNm, modulation, gain;
        private final double[] phases;

        Angle(AngleParameters a, Optics o) {
            kxPerPx = a.kx();
            kyPerPx = a.ky();
            phases = a.phases();
            kPerUm = o.toPerUm(a.kMagnitude());
            angleDeg = Math.toDegrees(a.angleRad());
            periodNm = a.periodPx() * o.pixelNm();
            modulation = a.modulation();
            gain = o.resolutionGain(a.kMagnitude());
        }

        /** Phase of each raw image of this angle (rad, relative to raw pixel (0, 0)). */
        public double[] phases() { return phases.clone(); }
    }

    private final int channel;
    private final double emissionNm;
    private final double expectedGain;
    private final List<Angle> angles;
    private final List<String> warnings;
    private final List<String> notes;
    private final EstimationResult estimate;
    private final boolean lowModulation;
    private final OutOfFocusLight outOfFocus;

    /** Report with the gain expected for a LAG SIM lens and SLM mode (thesis Table 2.1). */
    public QualityReport(int channel, Optics optics, Lens lens, SlmMode mode, IlluminationParameters params) {
        this(channel, optics, lens == Lens.CUSTOM ? Double.NaN : ResolutionTable.expectedGain(lens, optics.emissionNm(), mode),
                lens.label() + " lens in " + mode.label() + " mode", params, null);
    }

    /**
     * @param expectedGain the gain the instrument should give, NaN when unknown (then not compared)
     * @param expectedFrom what the expectation comes from, for the warning text
     * @param estimate the estimator's result for peak contrasts and notes, or null
     */
    public QualityReport(int channel, Optics optics, double expectedGain, String expectedFrom, IlluminationParameters params, EstimationResult estimate) {
        this(channel, optics, expectedGain, expectedFrom, params, estimate, null);
    }

    /**
     * @param outOfFocus the out-of-focus light measured on the estimation frame, or null when not measured
     */
    public QualityReport(int channel, Optics optics, double expectedGain, String expectedFrom, IlluminationParameters params, EstimationResult estimate,
                         OutOfFocusLight outOfFocus) {
        this.outOfFocus = outOfFocus;
        this.channel = channel;
        this.emissionNm = optics.emissionNm();
        this.expectedGain = expectedGain;
        List<Angle> a = new ArrayList<>();
        List<String> w = new ArrayList<>();
        boolean low = false;
        for (int i = 0; i < params.nAngles(); i++) {
            Angle q = new Angle(params.angle(i), optics);
            a.add(q);
            if (estimate != null && !estimate.found(i)) {
                w.add(String.format(Locale.ROOT, "channel %d angle %d: no illumination pattern found: %s", channel + 1, i + 1, estimate.failure(i)));
                continue;
            }
            if (!Double.isNaN(expectedGain) && Math.abs(q.gain - expectedGain) > GAIN_TOLERANCE * expectedGain)
                w.add(String.format(Locale.ROOT,
                        "channel %d angle %d: the pattern gives a resolution gain of %.2f, but %.2f is expected for the %s at %.0f nm (%.0f%% off): "
                                + "check the lens, SLM mode and emission settings (the pattern itself was found; the reconstruction uses it as found)",
                        channel + 1, i + 1, q.gain, expectedGain, expectedFrom, emissionNm, 100 * Math.abs(q.gain - expectedGain) / expectedGain));
            if (q.modulation < MIN_MODULATION) {
                low = true;
                w.add(String.format(Locale.ROOT,
                        "channel %d angle %d: modulation %.2f is below %.1f: the reconstruction may be noisy or show artefacts; "
                                + "capture higher-contrast SIM images (focus, less out-of-focus light, check the SLM and polarisation)",
                        channel + 1, i + 1, q.modulation, MIN_MODULATION));
            }
        }
        this.estimate = estimate;
        this.notes = estimate != null ? estimate.notes() : Collections.<String>emptyList();
        this.angles = Collections.unmodifiableList(a);
        this.warnings = Collections.unmodifiableList(w);
        this.lowModulation = low;
    }

    public int channel() { return channel; }
    /** The out-of-focus light of the estimation frame, or null when it was not measured. */
    public OutOfFocusLight outOfFocus() { return outOfFocus; }
    public double expectedGain() { return expectedGain; }
    public List<Angle> angles() { return angles; }
    public List<String> warnings() { return warnings; }
    public boolean lowModulation() { return lowModulation; }

    /** False when the estimator found no pattern in some angle (never false without an estimator result). */
    public boolean patternFound() { return estimate == null || estimate.allFound(); }

    /** The estimator's refusal message (starts with "no illumination pattern found"), or null when the pattern was found. */
    public String noPatternMessage() { return estimate == null ? null : estimate.noPatternMessage(channel); }

    /** The estimator's result behind this report, or null. */
    public EstimationResult estimate() { return estimate; }

    /** Corrections the estimator made (angles searched again), empty without an estimator result. */
    public List<String> notes() { return notes; }

    /** The table and the warnings, for the log and the result's Info. */
    public String text() {
        StringBuilder s = new StringBuilder(table());
        for (String n : notes) s.append("  note: ").append(n).append('\n');
        for (String w : warnings) s.append("  WARNING: ").append(w).append('\n');
        return s.toString();
    }

    /** The per-angle table alone. */
    public String table() {
        StringBuilder s = new StringBuilder(String.format(Locale.ROOT, "Channel %d (emission %.0f nm), expected resolution gain %s\n",
                channel + 1, emissionNm, Double.isNaN(expectedGain) ? "not known (custom lens, no Table 2.1 entry, or none given), so not compared" : String.format(Locale.ROOT, "%.2f", expectedGain)));
        s.append("  angle  kx, ky (cycles/px)   |k| (1/um)  direction(deg)  period(nm)  phases (rad)           modulation  gain\n");
        for (int i = 0; i < angles.size(); i++) {
            Angle q = angles.get(i);
            StringBuilder ph = new StringBuilder();
            for (double p : q.phases) ph.append(ph.length() == 0 ? "" : " ").append(String.format(Locale.ROOT, "%6.3f", p));
            s.append(String.format(Locale.ROOT, "  %5d  %8.5f %8.5f  %10.3f  %14.2f  %10.1f  %-21s  %10.3f  %4.2f\n",
                    i + 1, q.kxPerPx, q.kyPerPx, q.kPerUm, q.angleDeg, q.periodNm, ph, q.modulation, q.gain));
        }
        if (estimate != null) {
            s.append(String.format(Locale.ROOT, "  detection score (pattern found at %.1f or more; peak contrast in brackets):", PatternDecision.THRESHOLD));
            for (int i = 0; i < angles.size(); i++)
                s.append(String.format(Locale.ROOT, " %.1f (%.1f)%s", estimate.score(i), estimate.peakContrast(i), estimate.found(i) ? "" : " NOT FOUND"));
            s.append('\n');
        }
        if (outOfFocus != null) {
            s.append("  ").append(outOfFocus.describe());
            if (outOfFocus.measurable()) {
                s.append(" of the light above its floor is not modulated as in-focus light is (per angle");
                for (int i = 0; i < outOfFocus.nAngles(); i++)
                    s.append(String.format(Locale.ROOT, "%s %.0f %%", i == 0 ? "" : ",", 100 * Math.max(0, outOfFocus.fraction(i))));
                s.append(String.format(Locale.ROOT, "); of all the light over the background: %.0f %%", 100 * Math.max(0, outOfFocus.fluxFraction())));
            }
            s.append('\n');
        }
        return s.toString();
    }
}
