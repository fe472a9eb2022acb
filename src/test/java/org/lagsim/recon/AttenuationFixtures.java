package org.lagsim.recon;

import org.lagsim.simulate.Metrics;
import org.lagsim.simulate.SimulatedStack;

/** Measures of OTF attenuation against the simulator's truth: out-of-focus light kept, in-focus mean lost. */
final class AttenuationFixtures {
    private AttenuationFixtures() {}

    static final int BORDER = 12;

    /**
     * The out-of-focus light a reconstruction keeps at low frequencies: the thick sample's result
     * minus the same scene's without the layers (both with the same settings), in photons through
     * the scale that maps the thin result onto the band-limited in-focus truth, low-passed with a
     * Gaussian at 0.25 of the OTF cutoff, as an RMS relative to the true layers' low-passed image.
     */
    static double layerKept(float[] thickRec, float[] thinRec, SimulatedStack thin, SimulatedStack thick) {
        int n2 = 2 * thin.width();
        double support = thin.optics().cutoffCyclesPerPx() + thin.parameters().angle(0).kMagnitude();
        float[] truth = Metrics.bandLimit(thin.truth(0), n2, n2, 2, f -> f < support ? 1 : 0);
        double a = FilterFixtures.fitScale(thinRec, truth, n2, BORDER);
        float[] diff = new float[thickRec.length];
        for (int i = 0; i < diff.length; i++) diff[i] = (float) (a * (thickRec[i] - thinRec[i]));
        double f0 = 0.25 * thin.optics().cutoffCyclesPerPx();
        Metrics.RadialFilter low = f -> Math.exp(-(f / f0) * (f / f0));
        float[] ds = Metrics.bandLimit(diff, n2, n2, 2, low), ls = Metrics.bandLimit(thick.outOfFocus2x(), n2, n2, 2, low);
        double e2 = 0, e2t = 0;
        for (int y = BORDER; y < n2 - BORDER; y++)
            for (int x = BORDER; x < n2 - BORDER; x++) {
                int k = y * n2 + x;
                e2 += ds[k] * ds[k];
                e2t += ls[k] * ls[k];
            }
        return Math.sqrt(e2 / e2t);
    }

    /**
     * The in-focus mean an attenuated result loses against its structure, relative to the result
     * without attenuation: 1 - (ratio of the means) / (structure gain, the regression slope of the
     * attenuated result's deviations from its mean on the other's).
     */
    static double meanLoss(float[] on, float[] off, int n2, int border) {
        double mOn = 0, mOff = 0, n = 0;
        for (int y = border; y < n2 - border; y++)
            for (int x = border; x < n2 - border; x++) {
                mOn += on[y * n2 + x];
                mOff += off[y * n2 + x];
                n++;
            }
        mOn /= n;
        mOff /= n;
        double sxy = 0, sxx = 0;
        for (int y = border; y < n2 - border; y++)
            for (int x = border; x < n2 - border; x++) {
                double a = on[y * n2 + x] - mOn, c = off[y * n2 + x] - mOff;
                sxy += a * c;
                sxx += c * c;
            }
        return 1 - (mOn / mOff) / (sxy / sxx);
    }
}
