package org.lagsim.batch;

import org.lagsim.estimate.AngleParameters;
import org.lagsim.estimate.IlluminationParameters;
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
 * is below 0.5 (the reconstruction will be noisy or show artefacts).
 */
public final class QualityReport {
    public static final double GAIN_TOLERANCE = 0.05;
    public static final double MIN_MODULATION = 0.5;

    /** Figures for one angle. */
    public static final class Angle {
        public final double kxPerPx, kyPerPx, kPerUm, angleDeg, periodNm, modulation, gain;

        Angle(AngleParameters a, Optics o) {
            kxPerPx = a.kx();
            kyPerPx = a.ky();
            kPerUm = o.toPerUm(a.kMagnitude());
            angleDeg = Math.toDegrees(a.angleRad());
            periodNm = a.periodPx() * o.pixelNm();
            modulation = a.modulation();
            gain = o.resolutionGain(a.kMagnitude());
        }
    }

    private final int channel;
    private final double emissionNm;
    private final double expectedGain;
    private final List<Angle> angles;
    private final List<String> warnings;
    private final boolean lowModulation;

    public QualityReport(int channel, Optics optics, Lens lens, SlmMode mode, IlluminationParameters params) {
        this.channel = channel;
        this.emissionNm = optics.emissionNm();
        this.expectedGain = lens == Lens.CUSTOM ? Double.NaN : ResolutionTable.expectedGain(lens, optics.emissionNm(), mode);
        List<Angle> a = new ArrayList<>();
        List<String> w = new ArrayList<>();
        boolean low = false;
        for (int i = 0; i < params.nAngles(); i++) {
            Angle q = new Angle(params.angle(i), optics);
            a.add(q);
            if (!Double.isNaN(expectedGain) && Math.abs(q.gain - expectedGain) > GAIN_TOLERANCE * expectedGain)
                w.add(String.format(Locale.ROOT,
                        "channel %d angle %d: the pattern gives a resolution gain of %.2f, but %.2f is expected for the %s lens at %.0f nm in %s mode (%.0f%% off): "
                                + "check the lens, SLM mode and emission settings; if they are right, the pattern was not found (too little contrast or signal)",
                        channel + 1, i + 1, q.gain, expectedGain, lens.label(), emissionNm, mode.label(), 100 * Math.abs(q.gain - expectedGain) / expectedGain));
            if (q.modulation < MIN_MODULATION) {
                low = true;
                w.add(String.format(Locale.ROOT,
                        "channel %d angle %d: modulation %.2f is below %.1f: the reconstruction may be noisy or show artefacts; "
                                + "capture higher-contrast SIM images (focus, less out-of-focus light, check the SLM and polarisation)",
                        channel + 1, i + 1, q.modulation, MIN_MODULATION));
            }
        }
        this.angles = Collections.unmodifiableList(a);
        this.warnings = Collections.unmodifiableList(w);
        this.lowModulation = low;
    }

    public int channel() { return channel; }
    public double expectedGain() { return expectedGain; }
    public List<Angle> angles() { return angles; }
    public List<String> warnings() { return warnings; }
    public boolean lowModulation() { return lowModulation; }

    /** The table and the warnings, for the log and the result's Info. */
    public String text() {
        StringBuilder s = new StringBuilder(table());
        for (String w : warnings) s.append("  WARNING: ").append(w).append('\n');
        return s.toString();
    }

    /** The per-angle table alone. */
    public String table() {
        StringBuilder s = new StringBuilder(String.format(Locale.ROOT, "Channel %d (emission %.0f nm), expected resolution gain %s\n",
                channel + 1, emissionNm, Double.isNaN(expectedGain) ? "unknown (custom lens or no Table 2.1 entry)" : String.format(Locale.ROOT, "%.2f", expectedGain)));
        s.append("  angle  direction(deg)  period(nm)  k(1/um)  modulation  gain\n");
        for (int i = 0; i < angles.size(); i++) {
            Angle q = angles.get(i);
            s.append(String.format(Locale.ROOT, "  %5d  %14.2f  %10.1f  %7.3f  %10.3f  %4.2f\n", i + 1, q.angleDeg, q.periodNm, q.kPerUm, q.modulation, q.gain));
        }
        return s.toString();
    }
}
