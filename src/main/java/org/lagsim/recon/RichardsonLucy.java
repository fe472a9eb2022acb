package org.lagsim.recon;

/**
 * Richardson-Lucy deconvolution with a real, non-negative, symmetric transfer function given on
 * the FFT grid of the image (FFT order, otf[0] = 1), in float, with a positivity floor.
 */
public final class RichardsonLucy {
    public RichardsonLucy(int width, int height, float[] otf) {
        throw new UnsupportedOperationException("RL under construction");
    }

    /** Returns a new deconvolved image after the given number of steps. Thread-safe. */
    public float[] deconvolve(float[] image, int steps) {
        throw new UnsupportedOperationException("RL under construction");
    }
}
