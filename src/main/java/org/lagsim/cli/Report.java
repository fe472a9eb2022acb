package org.lagsim.cli;

import org.lagsim.estimate.EstimationResult;
import org.lagsim.estimate.IlluminationParameters;
import org.lagsim.estimate.QualityReport;
import org.lagsim.optics.Optics;

/** The quality report as the commands print it (no lens preset on the command line, so no expected gain). */
final class Report {
    private Report() {}

    static String format(EstimationResult r, Optics optics) {
        return new QualityReport(0, optics, Double.NaN, "", r.parameters(), r).text().trim();
    }

    static String format(IlluminationParameters params, Optics optics) {
        return new QualityReport(0, optics, Double.NaN, "", params, null).text().trim();
    }
}
