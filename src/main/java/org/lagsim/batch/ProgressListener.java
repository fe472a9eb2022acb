package org.lagsim.batch;

/**
 * Receives progress of long work: the fraction done, the estimated seconds left and a short status,
 * plus log lines (warnings, per-file errors, summaries). Implementations must be thread-safe:
 * frames are reconstructed on several threads.
 */
public interface ProgressListener {
    /** Ignores everything; for scripts that do not care. */
    ProgressListener SILENT = new ProgressListener() {
        @Override public void progress(double fraction, double etaSeconds, String status) {}
        @Override public void log(String line) {}
    };

    /** @param etaSeconds estimated time to completion, NaN when not yet known */
    void progress(double fraction, double etaSeconds, String status);

    void log(String line);
}
