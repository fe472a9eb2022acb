package org.lagsim.estimate;

import org.lagsim.optics.Optics;
import org.lagsim.recon.SimFrame;

/**
 * Finds the illumination parameters (k-vector, phases, modulation per angle) of a raw SIM frame
 * by cross-correlating the separated bands over the whole raw spectrum.
 */
public final class IlluminationEstimator {
    private IlluminationEstimator() {}

    /**
     * @param background camera offset subtracted from every pixel first
     * @throws IllegalArgumentException when no pattern can be found, with a message saying what to check
     */
    public static IlluminationParameters estimate(SimFrame frame, Optics optics, double background, EstimationSettings settings) {
        throw new UnsupportedOperationException("estimator under construction");
    }
}
