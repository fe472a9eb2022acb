package org.lagsim.recon;

import org.junit.jupiter.api.Test;
import org.lagsim.estimate.ParametersJson;
import org.lagsim.model.IlluminationParameters;
import org.lagsim.model.SimFrame;
import org.lagsim.optics.Optics;
import org.lagsim.simulate.SimulatedStack;
import org.lagsim.simulate.SimulationSettings;
import org.lagsim.simulate.Simulator;

import java.io.InputStreamReader;
import java.io.Reader;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;

import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The fast per-frame path gives the results of the plain one ({@link ReferenceReconstruction}):
 * same parameters (a fixed params.json with uneven phases and modulations) and filter settings,
 * every filter scheme, with and without attenuation, on a power-of-two field (transformed at its
 * own size) and on odd and mixed fields (padded), with uneven angle intensities; and with a
 * camera that undersamples (OTF cutoff beyond the raw Nyquist frequency), where the bands reach
 * the edges of the raw spectrum.
 */
class ResultsUnchangedTest {
    /** Float against double: the fast path is measured at about 1e-6 of the image maximum. */
    private static final double TOLERANCE = 1e-5;

    @Test
    void everySchemeMatchesThePlainPathOnPowerOfTwoAndPaddedFields() throws Exception {
        IlluminationParameters params = params();
        List<String> failures = new ArrayList<>();
        int[][] sizes = {{128, 128}, {101, 120}, {128, 96}};
        for (int[] size : sizes) {
            SimulatedStack stack = Simulator.simulate(SimulationSettings.preset("tirf100x").size(size[0], size[1]).seed(size[0] + size[1]).build());
            SimFrame frame = unevenAngles(stack.frame(0), stack.cameraOffset());
            Optics optics = stack.optics();
            List<FilterSettings> all = settings();
            for (int k = 0; k < all.size() + 2; k++) {
                FilterSettings f = all.get(k % all.size());
                // 100 nm pixels at NA 1.49: cutoff 0.57 cycles/px, beyond the raw Nyquist frequency.
                Optics o = k < all.size() ? optics : new Optics(optics.na(), optics.emissionNm(), 100);
                ReconstructionPlan plan = ReconstructionPlan.create(size[0], size[1], o, params, f);
                float[] fast = plan.reconstruct(frame, stack.cameraOffset());
                float[] ref = ReferenceReconstruction.reconstruct(plan, frame, stack.cameraOffset());
                double err = relativeError(fast, ref);
                String line = String.format("%dx%d %s%s%s: %.2e", size[0], size[1], f.scheme().label(), f.attenuation() ? " + attenuation" : "",
                        o == optics ? "" : ", undersampled", err);
                System.out.println(line);
                if (!(err <= TOLERANCE)) failures.add(line);
            }
        }
        assertTrue(failures.isEmpty(), "fast path differs from the plain one by more than " + TOLERANCE + " of the maximum: " + failures);
    }

    static IlluminationParameters params() throws Exception {
        try (Reader r = new InputStreamReader(ResultsUnchangedTest.class.getResourceAsStream("regression-params.json"), StandardCharsets.UTF_8)) {
            return ParametersJson.read(r, "regression-params.json");
        }
    }

    static List<FilterSettings> settings() {
        List<FilterSettings> out = new ArrayList<>();
        FilterSettings.Builder b = FilterSettings.builder().wienerParameter(0.03).apoCutoff(1.9).apoStrength(0.9).rlSteps(4);
        for (FilterScheme s : FilterScheme.values()) out.add(b.scheme(s).attenuation(false).build());
        out.add(b.scheme(FilterScheme.WIENER).attenuation(true).build());
        out.add(b.scheme(FilterScheme.RL_WIENER).attenuation(true).build());
        return out;
    }

    /** The frame with its second angle 15 % dimmer above the offset, as after bleaching, so the angle equalisation matters. */
    static SimFrame unevenAngles(SimFrame f, double offset) {
        float[][] planes = new float[f.nPlanes()][];
        for (int i = 0; i < planes.length; i++) {
            planes[i] = f.plane(i).clone();
            if (i / f.nPhases() == 1) for (int j = 0; j < planes[i].length; j++) planes[i][j] = (float) (offset + 0.85 * (planes[i][j] - offset));
        }
        return SimFrame.of(f.width(), f.height(), f.nAngles(), f.nPhases(), planes);
    }

    /** Largest difference relative to the largest magnitude of the reference. */
    static double relativeError(float[] a, float[] ref) {
        if (a.length != ref.length) return Double.POSITIVE_INFINITY;
        double max = 0, diff = 0;
        for (int i = 0; i < a.length; i++) {
            max = Math.max(max, Math.abs(ref[i]));
            diff = Math.max(diff, Math.abs(a[i] - ref[i]));
        }
        return diff / max;
    }
}
