package org.lagsim.check;

import org.junit.jupiter.api.Test;
import org.lagsim.estimate.EstimationSettings;
import org.lagsim.estimate.IlluminationEstimator;
import org.lagsim.layout.RawLayout;
import org.lagsim.layout.RawOrder;
import org.lagsim.model.IlluminationParameters;
import org.lagsim.model.SimFrame;
import org.lagsim.recon.Background;
import org.lagsim.recon.FilterSettings;
import org.lagsim.recon.ReconstructionPlan;
import org.lagsim.simulate.SimulatedStack;
import org.lagsim.simulate.Simulator;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** The modulation contrast map draws raw pixels at the camera's full scale in green, and only those. */
class SaturatedPixelsTest {

    @Test
    void pixelsAtFullScaleInTheRawDataAreGreenInTheModulationContrastMap() {
        for (long seed = 1; seed <= 2; seed++) {
            SimulatedStack s = Simulator.simulate(CheckFixtures.tirf(128, seed).build());
            SimFrame clean = s.frame(0);
            double bg = Background.estimate(clean);
            IlluminationParameters p = IlluminationEstimator.estimate(clean, s.optics(), bg, EstimationSettings.DEFAULT);
            // A 3 x 3 block at full scale of a 16-bit camera in every plane, away from the edges.
            int w = clean.width(), x0 = 40, y0 = 70;
            float[][] planes = new float[clean.nPlanes()][];
            for (int i = 0; i < planes.length; i++) {
                planes[i] = clean.plane(i).clone();
                for (int y = y0; y < y0 + 3; y++) for (int x = x0; x < x0 + 3; x++) planes[i][y * w + x] = 65535;
            }
            SimFrame sat = SimFrame.of(w, clean.height(), clean.nAngles(), clean.nPhases(), planes);
            Picture map = map(sat, s, bg, p), cleanMap = map(clean, s, bg, p);
            int mw = map.width();
            assertEquals(2 * w, mw);
            // The block's centre on the 2x grid: pure green at the full brightness of the result there.
            int at = (2 * (y0 + 1) + 1) * mw + 2 * (x0 + 1) + 1;
            assertEquals(0x00FF00, map.rgb()[at] & 0xFFFFFF, "seed " + seed);
            assertNotEquals(0x00FF00, cleanMap.rgb()[at] & 0xFFFFFF, "seed " + seed + ": without saturation the pixel has its MCNR colour");
            // No other pixel turns green: away from the block the pictures' hues are the clean map's.
            int green = 0;
            for (int i = 0; i < map.rgb().length; i++) {
                int c = map.rgb()[i];
                if ((c >> 16 & 255) == 0 && (c & 255) == 0 && (c >> 8 & 255) > 0) green++;
            }
            assertTrue(green >= 36 && green <= 36 + 8, "seed " + seed + ": " + green + " green pixels for a 3 x 3 raw block (36 on the 2x grid)");
        }
    }

    private static Picture map(SimFrame f, SimulatedStack s, double bg, IlluminationParameters p) {
        RawLayout layout = RawLayout.of(1, f.nPlanes(), 1, f.nAngles(), f.nPhases(), RawOrder.PHASES_FASTEST);
        IntensityProfile ip = IntensityProfile.measure(layout, 0, (c, z, t) -> f, bg);
        ChannelCheck.Result result = ChannelCheck.Result.ofPlan(
                ReconstructionPlan.create(f.width(), f.height(), s.optics(), p, FilterSettings.builder().build()), f, bg);
        return ChannelCheck.run(1, f, s.optics(), bg, p, null, ip, result).modulationContrastMap();
    }
}
