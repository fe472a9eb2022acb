package org.lagsim.estimate;

import org.lagsim.model.AngleParameters;
import org.lagsim.model.FrameCheck;
import org.lagsim.model.IlluminationParameters;
import org.lagsim.model.SimFrame;
import org.lagsim.optics.Optics;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.stream.IntStream;

/**
 * Finds the illumination parameters (k-vector, phases, modulation per angle) of a raw SIM frame,
 * and says per angle whether a pattern is there at all. The steps, each in its own class:
 * EstimationSpectra (windowed spectra of the estimation field), CorrelationMap (coarse search of
 * each angle over the whole raw spectrum), JointSelection (one peak per angle, chosen together so
 * they fit a 2-beam 3-angle instrument), AngleFit with KRefinement, PhaseFit and ModulationFit
 * (sub-bin k, per-image phases, modulation against the angle's own brightness), and
 * PatternDecision (the calibrated found / not-found rule).
 */
public final class IlluminationEstimator {
    /** Larger fields are searched coarsely on their central COARSE_FIELD_PX pixels (speed), then refined on the whole field. */
    static final int COARSE_FIELD_PX = 256;

    private IlluminationEstimator() {}

    /**
     * @param background camera offset subtracted from every pixel first
     * @throws NoPatternFoundException when an angle's pattern is not found, naming the angles
     * @throws IllegalArgumentException when the data or optics leave nothing to search, with a message saying what to check
     */
    public static IlluminationParameters estimate(SimFrame frame, Optics optics, double background, EstimationSettings settings) {
        EstimationResult r = estimateDetailed(frame, optics, background, settings);
        if (!r.allFound()) throw new NoPatternFoundException(r.noPatternMessage(), r);
        return r.parameters();
    }

    /**
     * As {@link #estimate}, but never refuses: the result says per angle whether the pattern was
     * found, with the scores, the measured modulation and notes on the choices made.
     */
    public static EstimationResult estimateDetailed(SimFrame frame, Optics optics, double background, EstimationSettings settings) {
        FrameCheck.check(frame);
        EstimationSpectra sp = new EstimationSpectra(frame, optics, background, settings.maxFieldPx());
        // The coarse search needs no more than a COARSE_FIELD_PX field to place the peak within a
        // fraction of that field's bin, and the refinement moves it from there on the whole field.
        EstimationSpectra coarse = Math.max(sp.cw, sp.ch) <= COARSE_FIELD_PX ? sp
                : new EstimationSpectra(frame, optics, background, Math.min(settings.maxFieldPx(), COARSE_FIELD_PX));
        int nA = sp.nA;
        CorrelationMap[] maps = new CorrelationMap[nA];
        IntStream.range(0, nA).parallel().forEach(a -> maps[a] = new CorrelationMap(coarse, a, settings));
        List<String> notes = Collections.synchronizedList(new ArrayList<>());
        JointSelection.Choice choice = JointSelection.choose(maps, notes);
        PeakCandidate[] chosen = choice.peaks;
        AngleFit[] fits = new AngleFit[nA];
        ModelBand model = new ModelBand(sp, background);
        IntStream.range(0, nA).parallel().forEach(a -> fits[a] = new AngleFit(sp, model, a, chosen[a], settings.perImagePhases()));
        List<AngleParameters> out = new ArrayList<>();
        double[] contrast = new double[nA], score = new double[nA], modulation = new double[nA];
        String[] failure = new String[nA];
        for (int a = 0; a < nA; a++) {
            contrast[a] = chosen[a].contrast;
            score[a] = choice.angleScores[a];
            modulation[a] = fits[a].modulation;
            failure[a] = PatternDecision.failure(choice.jointScore, score[a], modulation[a]);
            // An angle that was not found keeps its best-guess k and phases; its modulation only has to be valid for the record.
            double m = modulation[a];
            if (!(m > 0 && m <= 2)) m = Math.max(PatternDecision.MIN_MODULATION, Math.min(2, Double.isNaN(m) ? 0 : m));
            out.add(fits[a].toParameters(m));
        }
        PatternDecision.unconfirmed(failure);
        return new EstimationResult(new IlluminationParameters(out), contrast, choice.jointScore, score, modulation, failure, notes);
    }
}
