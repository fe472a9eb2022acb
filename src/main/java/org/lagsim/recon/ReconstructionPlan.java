package org.lagsim.recon;

import org.lagsim.estimate.IlluminationParameters;
import org.lagsim.optics.Optics;

/**
 * Everything that depends only on the field size, optics, illumination parameters and filter
 * settings, precomputed once: OTF weights, Wiener denominator, apodisation, attenuation. One plan
 * reconstructs any number of frames, from several threads at once.
 */
public final class ReconstructionPlan {
    private ReconstructionPlan() {}

    public static ReconstructionPlan create(int width, int height, Optics optics, IlluminationParameters params, FilterSettings filters) {
        throw new UnsupportedOperationException("plan under construction");
    }

    /** Raw field width and height this plan was built for. */
    public int width() { throw new UnsupportedOperationException(); }
    public int height() { throw new UnsupportedOperationException(); }

    /** Output is 2 width x 2 height, pixel (i, j) centred at raw coordinate (j/2, i/2). */
    public int outputWidth() { return 2 * width(); }
    public int outputHeight() { return 2 * height(); }

    /** Reconstructs one frame; the camera offset is subtracted first. Thread-safe. */
    public float[] reconstruct(SimFrame frame, double background) {
        throw new UnsupportedOperationException("plan under construction");
    }
}
