package org.lagsim.cli;

import org.lagsim.estimate.AngleParameters;
import org.lagsim.estimate.EstimationResult;
import org.lagsim.estimate.IlluminationParameters;
import org.lagsim.optics.Optics;

import java.util.Locale;

/**
 * The per-angle parameter table printed by the commands: k-vector in cycles/px and 1/um, angle,
 * pattern period, phases, modulation and the resolution gain the pattern implies, with warnings
 * for weak modulation and, for estimates, a doubtful correlation peak and the estimator's notes.
 */
final class Report {
    private Report() {}

    /** Below this peak contrast the estimator's own documentation calls the pattern doubtful. */
    private static final double DOUBTFUL_CONTRAST = 5;

    static String format(EstimationResult r, Optics optics) {
        IlluminationParameters params = r.parameters();
        StringBuilder s = new StringBuilder(format(params, optics)).append('\n');
        s.append("peak contrast:");
        for (int i = 0; i < params.nAngles(); i++) s.append(String.format(Locale.ROOT, " %.1f", r.peakContrast(i)));
        s.append('\n');
        for (int i = 0; i < params.nAngles(); i++) {
            if (r.peakContrast(i) < DOUBTFUL_CONTRAST)
                s.append(String.format(Locale.ROOT, "warning: angle %d stands out only %.1fx over its search ring: the pattern is doubtful; "
                        + "check NA, emission and pixel size, or give --expected-k%n", i + 1, r.peakContrast(i)));
        }
        for (String note : r.notes()) s.append("note: ").append(note).append('\n');
        return s.toString().trim();
    }

    static String format(IlluminationParameters params, Optics optics) {
        StringBuilder s = new StringBuilder("angle  kx, ky (cycles/px)    kx, ky (1/um)      angle(deg)  period(nm)  phases (rad)            modulation  gain\n");
        for (int i = 0; i < params.nAngles(); i++) {
            AngleParameters a = params.angle(i);
            StringBuilder ph = new StringBuilder();
            for (double p : a.phases()) ph.append(ph.length() == 0 ? "" : " ").append(String.format(Locale.ROOT, "%6.3f", p));
            s.append(String.format(Locale.ROOT, "%5d  %8.5f %8.5f  %8.4f %8.4f  %10.2f  %10.1f  %-22s  %10.3f  %4.2f%n",
                    i + 1, a.kx(), a.ky(), optics.toPerUm(a.kx()), optics.toPerUm(a.ky()), Math.toDegrees(a.angleRad()),
                    optics.pixelNm() * a.periodPx(), ph, a.modulation(), optics.resolutionGain(a.kMagnitude())));
        }
        for (int i = 0; i < params.nAngles(); i++) {
            if (params.angle(i).modulation() < 0.5)
                s.append(String.format(Locale.ROOT, "warning: angle %d has modulation %.2f < 0.5: expect weak resolution gain and artefacts%n",
                        i + 1, params.angle(i).modulation()));
        }
        return s.toString().trim();
    }
}
