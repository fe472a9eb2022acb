package org.lagsim.cli;

import org.lagsim.estimate.EstimationResult;
import org.lagsim.estimate.OutOfFocusLight;
import org.lagsim.estimate.QualityReport;
import org.lagsim.model.IlluminationParameters;
import org.lagsim.optics.Optics;

/** The quality report as the commands print it; the expected gain comes from --lens and --slm, when given. */
final class Report {
    private Report() {}

    static String format(EstimationResult r, Optics optics, double expectedGain, String expectedFrom) {
        return new QualityReport(0, optics, expectedGain, expectedFrom, r.parameters(), r).text().trim();
    }

    static String format(IlluminationParameters params, Optics optics) {
        return new QualityReport(0, optics, Double.NaN, "", params, null).text().trim();
    }

    /** With the out-of-focus light measured on the estimation frame (r may be null when the parameters were read). */
    static String format(EstimationResult r, IlluminationParameters params, Optics optics, double expectedGain, String expectedFrom, OutOfFocusLight oof) {
        return new QualityReport(0, optics, expectedGain, expectedFrom, params, r, oof).text().trim();
    }
}
