package org.lagsim.estimate;

import org.lagsim.model.AngleParameters;
import org.lagsim.model.BandSeparation;

/**
 * Everything after the coarse search for one angle: k refined to sub-bin accuracy (again on the
 * band separated with the fitted phases when the steps are not the nominal ones), the refinement's
 * bias removed, then the phases and the modulation fitted at the final k.
 */
final class AngleFit {
    private final EstimationSpectra sp;
    private final int angle;
    private final boolean perImagePhases;
    private final ModelBand model;
    private float[] modelBand;   // the +1 band modelled at the current k
    private float[] modelWeight; // where both OTFs are usable there, the OTF at f - k
    private float[] dataBand;    // the data's +1 band the last modulation fit separated
    // The last two modelled bands and their k: each costs two transforms, and the fits ask for the same k again.
    private final double[][] bandK = new double[2][];
    private final float[][] bands = new float[2][];
    double kx, ky;
    double[] phases;
    /** Measured modulation, not clamped (NaN when there was no signal to fit). */
    double modulation;

    AngleFit(EstimationSpectra sp, ModelBand model, int angle, PeakCandidate start, boolean perImagePhases) {
        this.sp = sp;
        this.angle = angle;
        this.perImagePhases = perImagePhases;
        this.model = model;
        double[] nominal = AngleParameters.equidistantPhases(0, sp.nP);
        refineOn(sp.plusBand(angle, BandSeparation.forPhases(nominal)), start.kx, start.ky);
        fitPhasesAndModulation();
        double k1x = kx, k1y = ky;
        float[] band1 = modelBand, weight1 = modelWeight;
        double[] phases1 = phases;
        double modulation1 = modulation;
        // Steps that are not the nominal ones leak the other bands into the nominal +1 band:
        // refine k again on the band separated with the fitted phases.
        if (maxStepDeviation(nominal) > 0.05) {
            refineOn(sp.plusBand(angle, BandSeparation.forPhases(phases)), kx, ky);
            // A refinement that wanders off by more than half a bin found a neighbouring ripple, not the peak.
            if (Math.hypot((kx - k1x) * sp.cw, (ky - k1y) * sp.ch) > 0.5) { kx = k1x; ky = k1y; }
        }
        removeRefinementBias(k1x, k1y, band1, weight1);
        // The fit at k1 already holds when k came back there (the correction was not kept).
        if (kx == k1x && ky == k1y) {
            phases = phases1;
            modulation = modulation1;
        } else fitPhasesAndModulation();
    }

    /** The modelled +1 band at (tx, ty), from the last two made when one was made at exactly this k. */
    private float[] bandAt(double tx, double ty) {
        for (int i = 0; i < 2; i++) if (bandK[i] != null && bandK[i][0] == tx && bandK[i][1] == ty) return bands[i];
        bandK[1] = bandK[0];
        bands[1] = bands[0];
        bandK[0] = new double[] {tx, ty};
        bands[0] = model.plusBand(tx, ty);
        return bands[0];
    }

    private void refineOn(float[] band, double startX, double startY) {
        double[] k = new KRefinement(sp.a2, sp.otfWeighted(band), sp.n, sp.m).refine(startX, startY);
        kx = k[0];
        ky = k[1];
    }

    /**
     * The correlation peak sits slightly off k because the overlap of the two bands' OTFs grows
     * towards smaller |k|. Refining on the model band (the object moved to exactly tk, blurred and
     * windowed like the data: ModelBand; it carries the mean image's noise, not the planes') measures
     * that offset near tk; subtracting it from the current k removes the bias. The model is least
     * exact for objects with a strongly periodic spectrum, whose leakage goes through the OTF ratio:
     * there it can predict a bias the data do not have (0.2 bins on an 84 px line-pair target). So
     * the correction is kept only when the data band matches the model band better at the corrected
     * k than at the measured one.
     */
    private void removeRefinementBias(double tkx, double tky, float[] modelBand, float[] weight) {
        double cx = kx, cy = ky;
        refineOn(modelBand, tkx, tky);
        double bx = kx - tkx, by = ky - tky;
        boolean small = Math.hypot(bx * sp.cw, by * sp.ch) <= 0.6; // a larger offset is not a bias: keep the measurement
        kx = cx;
        ky = cy;
        if (!small) return;
        // The band the modulation fit separated at k1: its phases differ from the final ones by the
        // common offset only, a unit factor on the band, which the normalised match does not see.
        float[] data = dataBand;
        if (ZeroOrderTemplates.match(bandAt(cx - bx, cy - by), data, weight) > ZeroOrderTemplates.match(bandAt(cx, cy), data, weight)) {
            kx = cx - bx;
            ky = cy - by;
        }
    }

    private void fitPhasesAndModulation() {
        ZeroOrderTemplates t = new ZeroOrderTemplates(sp, bandAt(kx, ky), kx, ky);
        modelBand = t.band;
        modelWeight = t.wk;
        double[] ph = new PhaseFit(sp, angle, t).fit(perImagePhases);
        ModulationFit mf = new ModulationFit(sp, angle, ph, t);
        dataBand = mf.dataBand;
        for (int p = 0; p < ph.length; p++) ph[p] += mf.phaseOffset;
        phases = ph;
        modulation = mf.modulation;
    }

    private double maxStepDeviation(double[] nominal) {
        double worst = 0;
        for (int p = 1; p < phases.length; p++) {
            double step = EstimationMath.wrap(phases[p] - phases[0]);
            double d = Math.min(Math.abs(EstimationMath.wrap(step - EstimationMath.wrap(nominal[p]))),
                    Math.abs(EstimationMath.wrap(step + EstimationMath.wrap(nominal[p]))));
            worst = Math.max(worst, d);
        }
        return worst;
    }

    double kMag() { return Math.hypot(kx, ky); }

    /** The parameters with phases for raw pixel (0, 0) (they were measured relative to the crop's first pixel). */
    AngleParameters toParameters(double modulationToReport) {
        double shift = 2 * Math.PI * (kx * sp.x0 + ky * sp.y0);
        double[] p = new double[phases.length];
        for (int i = 0; i < p.length; i++) p[i] = EstimationMath.wrap(phases[i] - shift);
        return new AngleParameters(kx, ky, p, modulationToReport);
    }
}
