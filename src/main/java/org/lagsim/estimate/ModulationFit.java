package org.lagsim.estimate;

import org.lagsim.model.BandSeparation;

/**
 * Modulation depth and the common phase offset of one angle: least-squares fit of the +1 band
 * (separated with the fitted phases) against the band the zero order predicts at k (ModelBand),
 * both seen through the OTF at f - k, with the noise power of the template removed from the
 * denominator. The template is the mean of all planes, so the fitted amplitude is divided by the
 * angle's brightness relative to that mean: m is measured against the angle's own zero order and
 * an angle brighter than the others (polarisation optics) does not read as higher modulation.
 */
final class ModulationFit {
    /** Modulation m of 1 + m cos(...) (not clamped: NaN when the fit has no signal) and the phase offset (rad). */
    final double modulation, phaseOffset;
    /** The data's +1 band separated with the phases given (before the offset is added). */
    final float[] dataBand;

    ModulationFit(EstimationSpectra sp, int angle, double[] phases, ZeroOrderTemplates t) {
        float[] plus = sp.plusBand(angle, BandSeparation.forPhases(phases));
        dataBand = plus;
        double nr = 0, ni = 0, den = 0, noise = 0;
        for (int i = 0; i < t.wk.length; i++) {
            if (t.wk[i] == 0) continue;
            double h0 = sp.otf[i], hs = t.wk[i];
            double ar = t.plus[2 * i] * hs, ai = t.plus[2 * i + 1] * hs;  // model side: the modelled band, through the OTF at f - k
            double br = plus[2 * i] * hs, bi = plus[2 * i + 1] * hs;     // data side: C+(f) H(f - k)
            nr += ar * br + ai * bi;
            ni += ar * bi - ai * br;
            den += ar * ar + ai * ai;
            // The model band is the zero order times H(f) / H(f - k), so its noise seen through
            // H(f - k) is the zero order's noise times H(f)^2 (to 0.97-1.12 measured on pure noise).
            noise += h0 * h0;
        }
        den -= noise * sp.c0NoisePerBin;
        if (den <= 0) {
            modulation = Double.NaN;
            phaseOffset = 0;
        } else {
            modulation = 2 * Math.hypot(nr, ni) / den / sp.relativeBrightness(angle);
            phaseOffset = Math.atan2(ni, nr);
        }
    }
}
