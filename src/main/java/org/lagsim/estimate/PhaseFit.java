package org.lagsim.estimate;

import org.lagsim.model.AngleParameters;
import org.lagsim.model.BandSeparation;

import java.util.Arrays;
import java.util.stream.IntStream;

/**
 * The phase of each raw image of one angle: each image (minus its zero order) is fitted, by least
 * squares, as z P + w M where P and M are the +1 and -1 bands the zero order predicts at +k and -k
 * (ModelBand); z and conj(w) both estimate (m/2) e^{i phase}. Three rounds alternate this fit with a
 * band separation that uses the fitted phases. Each image keeps its own phase only when the steps
 * differ from equidistant by more than the noise and those phases also separate the bands better;
 * otherwise the equidistant fit, which pools all images of the angle, is the more precise estimate.
 */
final class PhaseFit {
    /** Measured steps within this of equidistant (rad) are taken as equidistant. */
    private static final double EQUIDISTANT_TOLERANCE = 0.1;

    private final EstimationSpectra sp;
    private final int angle;
    private final ZeroOrderTemplates t;

    PhaseFit(EstimationSpectra sp, int angle, ZeroOrderTemplates templates) {
        this.sp = sp;
        this.angle = angle;
        this.t = templates;
    }

    /** Phases of the +k component, relative to the crop's first pixel, up to the common offset the modulation fit adds. */
    double[] fit(boolean perImagePhases) {
        int nP = sp.nP, nm = sp.n * sp.m;
        double[] ph = AngleParameters.equidistantPhases(0, nP);
        float[] zeroOrder = new float[2 * nm];
        for (int p = 0; p < nP; p++) {
            float[] s = sp.spec[angle * nP + p];
            for (int i = 0; i < 2 * nm; i++) zeroOrder[i] += s[i] / nP;
        }
        double[] sums = templateSums();
        for (int iter = 0; iter < 3; iter++) {
            double sigma = 0;
            double[][] r = new double[nP][];
            IntStream.range(0, nP).parallel().forEach(p -> r[p] = imagePhase(sp.spec[angle * nP + p], zeroOrder, sums));
            for (int p = 0; p < nP; p++) {
                ph[p] = r[p][0];
                sigma = Math.max(sigma, r[p][1]);
            }
            double[] eq = equidistantFit(ph);
            double tolerance = Math.max(EQUIDISTANT_TOLERANCE, 3 * sigma);
            // Even then, keep them only if they separate the bands better: the +1 band must then
            // match the modelled band more closely than with equidistant steps.
            if (!perImagePhases || !separable(ph) || maxDeviation(ph, eq) < tolerance || bandMatch(eq) >= bandMatch(ph)) ph = eq;
            if (iter == 2) break; // the zero order for a next round is not needed
            BandSeparation sep = BandSeparation.forPhases(ph);
            Arrays.fill(zeroOrder, 0f);
            for (int p = 0; p < nP; p++) {
                float[] s = sp.spec[angle * nP + p];
                float z = (float) sep.zero(p);
                for (int i = 0; i < 2 * nm; i++) zeroOrder[i] += z * s[i];
            }
        }
        return ph;
    }

    /** The sums of the image fit that depend on the templates only: app, amm, w2pp, w2mm, apmR, apmI. */
    private double[] templateSums() {
        float[] tp = t.plus, tm = t.minus, wt = t.weight;
        double app = 0, amm = 0, apmR = 0, apmI = 0, w2pp = 0, w2mm = 0;
        for (int i = 0; i < wt.length; i++) {
            double w = wt[i];
            if (w == 0) continue;
            double pr = tp[2 * i], pi = tp[2 * i + 1], mr = tm[2 * i], mi = tm[2 * i + 1];
            app += w * (pr * pr + pi * pi);
            amm += w * (mr * mr + mi * mi);
            w2pp += w * w * (pr * pr + pi * pi);
            w2mm += w * w * (mr * mr + mi * mi);
            apmR += w * (pr * mr + pi * mi);   // conj(p) m
            apmI += w * (pr * mi - pi * mr);
        }
        return new double[] {app, amm, w2pp, w2mm, apmR, apmI};
    }

    /**
     * Phase of one raw image and its uncertainty: least-squares fit of (image - zero order) = z P + w M
     * over the frequencies where the templates exist, with z = (m/2) e^{i phi} and w = (m/2) e^{-i phi}.
     */
    private double[] imagePhase(float[] s, float[] zeroOrder, double[] sums) {
        float[] tp = t.plus, tm = t.minus, wt = t.weight;
        double app = sums[0], amm = sums[1], w2pp = sums[2], w2mm = sums[3], apmR = sums[4], apmI = sums[5];
        double bpR = 0, bpI = 0, bmR = 0, bmI = 0;
        for (int i = 0; i < wt.length; i++) {
            double w = wt[i];
            if (w == 0) continue;
            double xr = s[2 * i] - zeroOrder[2 * i], xi = s[2 * i + 1] - zeroOrder[2 * i + 1];
            double pr = tp[2 * i], pi = tp[2 * i + 1], mr = tm[2 * i], mi = tm[2 * i + 1];
            bpR += w * (pr * xr + pi * xi);    // conj(p) x
            bpI += w * (pr * xi - pi * xr);
            bmR += w * (mr * xr + mi * xi);    // conj(m) x
            bmI += w * (mr * xi - mi * xr);
        }
        // Solve [app, apm; conj(apm), amm] [z; w] = [bp; bm].
        double detR = app * amm - (apmR * apmR + apmI * apmI);
        double zr, zi, wr, wi;
        if (app > 0 && amm > 0 && detR > 1e-9 * app * amm) {
            zr = (amm * bpR - (apmR * bmR - apmI * bmI)) / detR;
            zi = (amm * bpI - (apmR * bmI + apmI * bmR)) / detR;
            wr = (app * bmR - (apmR * bpR + apmI * bpI)) / detR;
            wi = (app * bmI - (apmR * bpI - apmI * bpR)) / detR;
        } else {
            zr = app > 0 ? bpR / app : 0;
            zi = app > 0 ? bpI / app : 0;
            wr = amm > 0 ? bmR / amm : 0;
            wi = amm > 0 ? bmI / amm : 0;
        }
        // z and conj(w) both estimate (m/2) e^{i phi}. Phase uncertainty from the noise of the
        // image's spectrum propagated through the weighted fit (the templates' own noise ignored).
        double varZ = (app > 0 ? w2pp / (app * app) : 0) + (amm > 0 ? w2mm / (amm * amm) : 0);
        double amp = Math.hypot(zr + wr, zi - wi);
        double sigma = amp > 0 ? Math.sqrt(sp.noisePerBin * varZ / 2) / amp * 2 : Math.PI;
        return new double[] {Math.atan2(zi - wi, zr + wr), sigma};
    }

    /**
     * Normalised match (0..1) of the +1 band separated with these phases against the modelled band,
     * both seen through the OTF at f - k.
     */
    private double bandMatch(double[] ph) {
        return ZeroOrderTemplates.match(t.plus, sp.plusBand(angle, BandSeparation.forPhases(ph)), t.wk);
    }

    private static double maxDeviation(double[] a, double[] b) {
        double d = 0;
        for (int p = 0; p < a.length; p++) d = Math.max(d, Math.abs(EstimationMath.wrap(a[p] - b[p])));
        return d;
    }

    /** Per-image phases too close together to separate the bands mean a failed fit, not real steps. */
    private static boolean separable(double[] ph) {
        for (int p = 0; p < ph.length; p++)
            for (int r = p + 1; r < ph.length; r++)
                if (Math.abs(EstimationMath.wrap(ph[p] - ph[r])) < 0.5) return false;
        return true;
    }

    /** Equidistant phases closest to the measured ones: the step direction from the measured steps, then one offset. */
    static double[] equidistantFit(double[] ph) {
        int nP = ph.length;
        double s1 = 0;
        for (int p = 1; p < nP; p++) s1 += Math.cos(EstimationMath.wrap(ph[p] - ph[0] - 2 * Math.PI * p / nP));
        double sign = s1 >= 0 ? 1 : -1;
        double cr = 0, ci = 0;
        for (int p = 0; p < nP; p++) {
            double d = ph[p] - sign * 2 * Math.PI * p / nP;
            cr += Math.cos(d);
            ci += Math.sin(d);
        }
        double p0 = Math.atan2(ci, cr);
        double[] out = new double[nP];
        for (int p = 0; p < nP; p++) out[p] = p0 + sign * 2 * Math.PI * p / nP;
        return out;
    }
}
