package org.lagsim.estimate;

import org.junit.jupiter.api.Test;
import org.lagsim.optics.Lens;
import org.lagsim.optics.Optics;
import org.lagsim.optics.ResolutionTable;
import org.lagsim.optics.SlmMode;
import org.lagsim.testdata.Patterns;

import static org.junit.jupiter.api.Assertions.*;

class QualityReportTest {
    @Test
    void theExpectedPatternGivesNoWarning() {
        Optics o = Lens.TIRF_100X.optics(525);
        double k = ResolutionTable.expectedPatternCyclesPerPx(Lens.TIRF_100X, 525, SlmMode.SIM);
        QualityReport r = new QualityReport(0, o, Lens.TIRF_100X, SlmMode.SIM, Patterns.threeAngles(k, 0.8));
        assertTrue(r.warnings().isEmpty(), r.text());
        assertEquals(1.78, r.angles().get(0).gain, 1e-6);
        assertEquals(65 / k, r.angles().get(0).periodNm, 1e-6);
    }

    @Test
    void aGainOffByMoreThanFivePercentAndLowModulationAreWarned() {
        Optics o = Lens.TIRF_100X.optics(525);
        double k = ResolutionTable.expectedPatternCyclesPerPx(Lens.TIRF_100X, 525, SlmMode.TIRF_SIM);
        // TIRF-SIM pattern (gain 2.04) while the user set SIM mode (1.78 expected): 15 % off
        QualityReport r = new QualityReport(1, o, Lens.TIRF_100X, SlmMode.SIM, Patterns.threeAngles(k, 0.3));
        assertEquals(6, r.warnings().size(), r.text());
        assertTrue(r.lowModulation());
        assertTrue(r.warnings().get(0).contains("channel 2 angle 1") && r.warnings().get(0).contains("2.04") && r.warnings().get(0).contains("1.78"));
        assertTrue(r.text().contains("modulation 0.30 is below 0.5"), r.text());
    }

    @Test
    void aCustomLensHasNoExpectation() {
        QualityReport r = new QualityReport(0, new Optics(1.4, 525, 80), Lens.CUSTOM, SlmMode.SIM, Patterns.threeAngles(0.3, 0.9));
        assertTrue(Double.isNaN(r.expectedGain()));
        assertTrue(r.warnings().isEmpty());
    }

}
