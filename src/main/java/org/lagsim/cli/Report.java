package org.lagsim.cli;

import org.lagsim.estimate.AngleParameters;
import org.lagsim.estimate.IlluminationParameters;
import org.lagsim.optics.Optics;

import java.util.Locale;

/**
 * The per-angle parameter table printed by the commands: k-vector in cycles/px and 1/um, angle,
 * pattern period, phases, modulation and the resolution gain the pattern implies, with a warning
 * for weak modulation.
 */
final class Report {
    private Report() {}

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
