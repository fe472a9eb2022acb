package org.lagsim.estimate;

import org.lagsim.model.AngleParameters;
import org.lagsim.model.FrameCheck;
import org.lagsim.model.IlluminationParameters;
import org.lagsim.model.SimFrame;
import org.lagsim.optics.Optics;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.concurrent.ForkJoinPool;
import java.util.concurrent.ForkJoinTask;
import java.util.function.IntConsumer;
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
     * The task's result; its own exception when it failed: join rethrows an exception thrown on
     * another thread as a copy whose message is the original's toString() and whose cause is the
     * original, which is what the caller should see.
     */
    private static <T> T joined(ForkJoinTask<T> task) {
        try {
            return task.join();
        } catch (RuntimeException e) {
            Throwable c = e.getCause();
            if (c instanceof RuntimeException && c.getClass() == e.getClass() && c.toString().equals(e.getMessage())) throw (RuntimeException) c;
            throw e;
        }
    }

    /** Joins every task (none is left running on the pool), then throws the first failure. */
    private static void joinedAll(List<? extends ForkJoinTask<?>> tasks) {
        RuntimeException first = null;
        for (ForkJoinTask<?> t : tasks) {
            try {
                joined(t);
            } catch (RuntimeException e) {
                if (first == null) first = e;
            }
        }
        if (first != null) throw first;
    }

    /**
     * Runs the task for every angle at once. With fewer cores than angles (3 angles on 2 cores)
     * a pool of one thread per angle shares the cores among all angles until all are done, where
     * splitting the angles among the cores would leave one core idle while the last angle runs
     * (each angle's steps are a chain, only partly parallel inside).
     */
    private static void perAngle(int nA, IntConsumer task) {
        ForkJoinPool pool = nA <= Runtime.getRuntime().availableProcessors() ? ForkJoinPool.commonPool() : AnglePool.POOL;
        List<ForkJoinTask<?>> tasks = new ArrayList<>();
        for (int a = 0; a < nA; a++) {
            int angle = a;
            tasks.add(pool.submit(() -> task.accept(angle)));
        }
        joinedAll(tasks);
    }

    /**
     * One thread more than cores, kept for the process (its threads keep their FFT plans between
     * estimations of a series, which a new pool's threads would build again; idle workers retire
     * after about a minute, so after a pause the plans are built once more). Its threads are
     * daemons, as in every ForkJoinPool.
     */
    private static final class AnglePool {
        static final ForkJoinPool POOL = new ForkJoinPool(Runtime.getRuntime().availableProcessors() + 1);
    }

    /** The search, while the forked task runs beside it; when the search fails, the task is finished first (not left running on the pool), then the search's failure goes on. */
    private static JointSelection.Choice searchBeside(ForkJoinTask<?> beside, java.util.function.Supplier<JointSelection.Choice> search) {
        try {
            return search.get();
        } catch (RuntimeException | Error e) {
            try {
                beside.join();
            } catch (RuntimeException ignored) {
                // the search's own failure is the one to report
            }
            throw e;
        }
    }

    /** The coarse search of all angles on these spectra and the joint choice of one peak per angle. */
    private static JointSelection.Choice search(EstimationSpectra coarse, EstimationSettings settings, List<String> notes) {
        CorrelationMap[] maps = new CorrelationMap[coarse.nA];
        IntStream.range(0, coarse.nA).parallel().forEach(a -> maps[a] = new CorrelationMap(coarse, a, settings));
        return JointSelection.choose(maps, notes);
    }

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
        // The coarse search needs no more than a COARSE_FIELD_PX field to place the peak within a
        // fraction of that field's bin, and the refinement moves it from there on the whole field.
        boolean separateCoarse = Math.min(frame.width(), settings.maxFieldPx()) > COARSE_FIELD_PX
                || Math.min(frame.height(), settings.maxFieldPx()) > COARSE_FIELD_PX;
        List<String> notes = Collections.synchronizedList(new ArrayList<>());
        JointSelection.Choice choice;
        EstimationSpectra sp;
        ModelBand model;
        if (separateCoarse) {
            // The coarse search and the whole field's spectra (with the model band's tables) do not depend on each other: one core each.
            ForkJoinTask<ModelBand> fine = ForkJoinTask.adapt(() -> new ModelBand(new EstimationSpectra(frame, optics, background, settings.maxFieldPx(), false, true), background)).fork();
            choice = searchBeside(fine, () -> search(new EstimationSpectra(frame, optics, background, Math.min(settings.maxFieldPx(), COARSE_FIELD_PX), true, false), settings, notes));
            model = joined(fine);
            sp = model.spectra();
        } else {
            sp = new EstimationSpectra(frame, optics, background, settings.maxFieldPx());
            EstimationSpectra whole = sp;
            ForkJoinTask<ModelBand> tables = ForkJoinTask.adapt(() -> new ModelBand(whole, background)).fork();
            choice = searchBeside(tables, () -> search(whole, settings, notes));
            model = joined(tables);
        }
        int nA = sp.nA;
        PeakCandidate[] chosen = choice.peaks;
        AngleFit[] fits = new AngleFit[nA];
        perAngle(nA, a -> fits[a] = new AngleFit(sp, model, a, chosen[a], settings.perImagePhases()));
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
