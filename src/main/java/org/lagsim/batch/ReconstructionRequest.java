package org.lagsim.batch;

import org.lagsim.estimate.EstimationSettings;
import org.lagsim.optics.Lens;
import org.lagsim.optics.Optics;
import org.lagsim.optics.SlmMode;
import org.lagsim.recon.FilterSettings;

import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Locale;

/**
 * What to reconstruct with: optics per channel, lens and SLM mode (for the expected gain and to
 * narrow the pattern search), filter settings, which SIM frame the pattern is estimated from, the
 * camera offset, and whether the Wiener parameter adapts to the data (Fast LAG SIM).
 */
public final class ReconstructionRequest {
    private final List<Optics> optics;
    private final Lens lens;
    private final SlmMode mode;
    private final FilterSettings filters;
    private final boolean adaptiveWiener;
    private final int estimationSlice;
    private final int estimationFrame;
    private final double background;
    private final int threads;
    private final Sectioning sectioning;

    /**
     * @param optics one per channel
     * @param estimationSlice 1-based slice to estimate from, 0 = the sharpest slice
     * @param estimationFrame 1-based frame to estimate from, 0 = the first
     * @param background camera offset in ADU, negative or NaN = estimate from the data
     * @param threads worker threads, 0 = all cores
     */
    public ReconstructionRequest(List<Optics> optics, Lens lens, SlmMode mode, FilterSettings filters, boolean adaptiveWiener,
                                 int estimationSlice, int estimationFrame, double background, int threads) {
        this(optics, lens, mode, filters, adaptiveWiener, estimationSlice, estimationFrame, background, threads, Sectioning.OFF);
    }

    /**
     * @param sectioning optical sectioning: off (the filters as given), on, or auto (on when the
     *     measured out-of-focus light is above {@link org.lagsim.estimate.OutOfFocusLight#SECTIONING_THRESHOLD})
     */
    public ReconstructionRequest(List<Optics> optics, Lens lens, SlmMode mode, FilterSettings filters, boolean adaptiveWiener,
                                 int estimationSlice, int estimationFrame, double background, int threads, Sectioning sectioning) {
        if (sectioning == null) throw new IllegalArgumentException("choose optical sectioning: auto, on or off");
        this.sectioning = sectioning;
        if (optics.isEmpty()) throw new IllegalArgumentException("give the optics of at least one channel");
        if (estimationSlice < 0 || estimationFrame < 0)
            throw new IllegalArgumentException("estimation slice/frame must be 0 (automatic) or a 1-based index");
        this.optics = Collections.unmodifiableList(new ArrayList<>(optics));
        this.lens = lens;
        this.mode = mode;
        this.filters = filters;
        this.adaptiveWiener = adaptiveWiener;
        this.estimationSlice = estimationSlice;
        this.estimationFrame = estimationFrame;
        this.background = background;
        this.threads = threads;
    }

    public List<Optics> optics() { return optics; }
    /** Optics of channel c; a single entry serves every channel. */
    public Optics optics(int c) { return optics.get(Math.min(c, optics.size() - 1)); }
    public Lens lens() { return lens; }
    public SlmMode mode() { return mode; }
    public FilterSettings filters() { return filters; }
    public boolean adaptiveWiener() { return adaptiveWiener; }
    public Sectioning sectioning() { return sectioning; }
    public int estimationSlice() { return estimationSlice; }
    public int estimationFrame() { return estimationFrame; }
    public double background() { return background; }
    public boolean estimateBackground() { return Double.isNaN(background) || background < 0; }
    public int threads() { return threads > 0 ? threads : Runtime.getRuntime().availableProcessors(); }

    /**
     * Pattern search for channel c: the whole spectrum, as on the command line. The lens preset's
     * Table 2.1 frequency is not used to narrow it: with the wrong SLM mode selected (TIRF-SIM data
     * reconstructed in SIM mode, say) the true pattern lies outside the narrowed ring and a wrong peak
     * inside it would be returned; the quality report compares the found pattern with Table 2.1 instead.
     */
    public EstimationSettings estimationSettings(int c) {
        return EstimationSettings.DEFAULT;
    }

    @Override
    public String toString() {
        StringBuilder s = new StringBuilder();
        s.append("lens=").append(lens.label()).append(", SLM mode=").append(mode.label());
        for (int c = 0; c < optics.size(); c++) s.append(", channel ").append(c + 1).append(": ").append(optics.get(c));
        s.append(", ").append(adaptiveWiener ? "Wiener parameter adapted to the data, " : "").append(filters);
        if (sectioning != Sectioning.OFF) s.append(", optical sectioning ").append(sectioning.key());
        s.append(String.format(Locale.ROOT, ", estimation slice=%s, estimation frame=%s, background=%s",
                estimationSlice == 0 ? "sharpest" : String.valueOf(estimationSlice),
                estimationFrame == 0 ? "first" : String.valueOf(estimationFrame),
                estimateBackground() ? "estimated" : String.format(Locale.ROOT, "%.1f ADU", background)));
        return s.toString();
    }
}
