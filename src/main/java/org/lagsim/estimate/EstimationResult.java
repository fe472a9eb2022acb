package org.lagsim.estimate;

import org.lagsim.model.IlluminationParameters;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Locale;

/**
 * The estimated illumination parameters with what the estimator saw: per angle whether the pattern
 * was found (PatternDecision) and, when not, why; the detection score the decision used; the
 * contrast of the correlation peak over its search ring; the measured modulation (not clamped);
 * and notes about choices it made (peaks dropped as artefacts, angles searched where the others
 * predict the pattern). The parameters of an angle that was not found are the best guess, for
 * inspection only: reconstructing with them would invent a pattern.
 */
public final class EstimationResult {
    private final IlluminationParameters parameters;
    private final double[] peakContrast;
    private final double jointScore;
    private final double[] score;
    private final double[] modulation;
    private final String[] failure;
    private final List<String> notes;

    /**
     * @param failure per angle null when found, else why not
     * @param modulation per angle the measured modulation (may lie outside what the parameters can hold)
     */
    public EstimationResult(IlluminationParameters parameters, double[] peakContrast, double jointScore, double[] score, double[] modulation,
                            String[] failure, List<String> notes) {
        this.parameters = parameters;
        this.jointScore = jointScore;
        this.peakContrast = peakContrast.clone();
        this.score = score.clone();
        this.modulation = modulation.clone();
        this.failure = failure.clone();
        this.notes = Collections.unmodifiableList(new ArrayList<>(notes));
    }

    public IlluminationParameters parameters() { return parameters; }

    public int nAngles() { return parameters.nAngles(); }

    /** Correlation peak height over the mean of its search ring, per angle. */
    public double peakContrast(int angle) { return peakContrast[angle]; }

    /** The detection score of all angles' peaks together over the whole spectrum (PatternDecision); at least PatternDecision.THRESHOLD when found. */
    public double jointScore() { return jointScore; }

    /**
     * The detection score of the angle's peak within the region the other angles' peaks leave for it
     * (PatternDecision); at least PatternDecision.THRESHOLD when found.
     */
    public double score(int angle) { return score[angle]; }

    /** The modulation as measured (NaN when the fit found no signal). */
    public double measuredModulation(int angle) { return modulation[angle]; }

    public boolean found(int angle) { return failure[angle] == null; }

    /** Why the angle's pattern was not found, or null when it was. */
    public String failure(int angle) { return failure[angle]; }

    public boolean allFound() {
        for (String f : failure) if (f != null) return false;
        return true;
    }

    /** 1-based numbers of the angles whose pattern was not found, e.g. "1, 3". */
    public String notFoundAngles() {
        StringBuilder s = new StringBuilder();
        for (int a = 0; a < failure.length; a++) if (failure[a] != null) s.append(s.length() == 0 ? "" : ", ").append(a + 1);
        return s.toString();
    }

    /**
     * The refusal message: starts with "no illumination pattern found", names the angles and why,
     * and says what to check. Null when every angle was found.
     */
    public String noPatternMessage() { return noPatternMessage(-1); }

    /** As {@link #noPatternMessage()}, naming the 0-based channel (negative: none). */
    public String noPatternMessage(int channel) {
        if (allFound()) return null;
        StringBuilder s = new StringBuilder("no illumination pattern found in ");
        if (channel >= 0) s.append("channel ").append(channel + 1).append(", ");
        s.append("angle");
        s.append(notFoundAngles().contains(",") ? "s " : " ").append(notFoundAngles()).append(" (");
        boolean first = true;
        for (int a = 0; a < failure.length; a++) {
            if (failure[a] == null) continue;
            s.append(first ? "" : "; ").append(String.format(Locale.ROOT, "angle %d: %s", a + 1, failure[a]));
            first = false;
        }
        s.append("): the data look like widefield images or noise. Check that this is a raw SIM stack with the right raw order "
                + "(9 planes per frame, 3 angles x 3 phases), that NA, emission and pixel size are right, and that the frame is in focus "
                + "and bright enough; reconstruct a widefield image instead if there is no pattern");
        return s.toString();
    }

    public List<String> notes() { return notes; }
}
