package org.lagsim.batch;

/** Polled between frames and files, so a user can stop a long run (in ImageJ: the Esc key). */
public interface Cancellation {
    Cancellation NEVER = () -> false;

    boolean isCancelled();

    /** Thrown out of a run when the user cancelled; nothing half-written is left behind. */
    final class CancelledException extends RuntimeException {
        private static final long serialVersionUID = 1L;

        public CancelledException() { super("cancelled by the user"); }
    }

    /** Throws CancelledException when cancelled. */
    default void check() {
        if (isCancelled()) throw new CancelledException();
    }
}
