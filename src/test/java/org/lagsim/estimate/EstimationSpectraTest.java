package org.lagsim.estimate;

import org.junit.jupiter.api.Test;
import org.lagsim.fourier.Fft2D;
import org.lagsim.fourier.Spectra;
import org.lagsim.simulate.SimulatedStack;
import org.lagsim.simulate.SimulationSettings;
import org.lagsim.simulate.Simulator;

import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The coarse search's whitened zero order on the 2x grid is the transform of the whitened
 * spectrum: packed with the OTF-weighted zero order into one transform it was wrong by 5 times its
 * own size on this field (that one's rounding errors and padded Nyquist bins).
 */
class EstimationSpectraTest {
    @Test
    void theWhitenedZeroOrderIsItsOwnTransform() {
        SimulatedStack s = Simulator.simulate(SimulationSettings.preset("tirf100x").size(84)
                .sample(SimulationSettings.Sample.LINE_PAIRS).peakPhotons(1e6).seed(2).build());
        EstimationSpectra sp = new EstimationSpectra(s.frame(0), s.optics(), s.cameraOffset(), 512);
        float[] ref = Spectra.zeroPadToDouble(sp.whitened(sp.c0, sp.c0NoisePerBin), sp.n, sp.m);
        Fft2D.of(sp.n2, sp.m2).inverse(ref);
        double d = 0, mx = 0;
        for (int i = 0; i < ref.length; i += 2) {
            d = Math.max(d, Math.abs(ref[i] - sp.a2w[i]));
            mx = Math.max(mx, Math.abs(ref[i]));
        }
        System.out.printf("whitened zero order on the 2x grid: relative error %.2e%n", d / mx);
        assertTrue(d / mx < 2e-7, "relative error " + d / mx);
    }
}
