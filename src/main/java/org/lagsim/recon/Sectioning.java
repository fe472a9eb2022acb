package org.lagsim.recon;

/**
 * Optical-sectioning-only reconstruction from 3 phases at widefield sampling (thesis eq. 2.2, 2.3):
 * square-law or homodyne detection, per angle or averaged over angles.
 */
public final class Sectioning {
    private Sectioning() {}

    /** Detection method. */
    public enum Method { SQUARE_LAW, HOMODYNE }

    /** @param angle angle index, or -1 to average over all angles */
    public static float[] reconstruct(SimFrame frame, double background, Method method, int angle) {
        throw new UnsupportedOperationException("sectioning under construction");
    }
}
