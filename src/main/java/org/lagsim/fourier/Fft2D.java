package org.lagsim.fourier;

import org.jtransforms.fft.FloatFFT_2D;
import pl.edu.icm.jlargearrays.ConcurrencyUtils;

import java.util.LinkedHashMap;
import java.util.Map;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;

/**
 * Complex 2D FFT on interleaved float arrays (re, im per pixel, row-major), over JTransforms.
 * Convention: forward F(u,v) = sum f(x,y) exp(-2 pi i (u x / w + v y / h)); inverse is scaled by 1/(w h).
 * Plans (twiddle tables) are cached per thread for the last few sizes used, because building one
 * costs tens of ms at 1024 px and JTransforms plans are not documented as safe to share between
 * threads. The reconstruction itself uses {@link RowColumnFft}, whose plans belong to its plan.
 */
public final class Fft2D {
    /** Sizes whose plans a thread keeps: a long Fiji session sees many image sizes, its threads live on. */
    private static final int SIZES_KEPT = 8;

    private static final ThreadLocal<Map<Long, Fft2D>> CACHE = ThreadLocal.withInitial(Fft2D::recentSizes);

    /** A map that keeps the SIZES_KEPT most recently used entries (per-thread plan caches of a long session). */
    static <K, V> Map<K, V> recentSizes() {
        return new LinkedHashMap<K, V>(16, 0.75f, true) {
            private static final long serialVersionUID = 1L;

            @Override
            protected boolean removeEldestEntry(Map.Entry<K, V> eldest) { return size() > SIZES_KEPT; }
        };
    }

    /**
     * Makes JTransforms single-threaded with a daemon pool, for a process of our own that
     * parallelises across frames and angles instead (the command line; one FFT per thread scales
     * better on few cores, and JTransforms' default pool is non-daemon and would keep a JVM alive
     * for a minute). JTransforms' settings are global, so the Fiji commands leave them alone: other
     * plugins in the same Fiji may rely on its internal threading.
     */
    public static synchronized void preferParallelFrames() {
        ConcurrencyUtils.setNumberOfThreads(1);
        ExecutorService daemonPool = Executors.newCachedThreadPool(r -> {
            Thread t = new Thread(r, "lagsim-fft");
            t.setDaemon(true);
            return t;
        });
        ConcurrencyUtils.setThreadPool(daemonPool);
    }

    private final int width;
    private final int height;
    private final FloatFFT_2D fft;

    private Fft2D(int width, int height) {
        this.width = width;
        this.height = height;
        this.fft = new FloatFFT_2D(height, width);
    }

    /** The cached transform of this thread for a width x height image. */
    public static Fft2D of(int width, int height) {
        long key = ((long) width << 32) | height;
        return CACHE.get().computeIfAbsent(key, k -> new Fft2D(width, height));
    }

    public int width() { return width; }
    public int height() { return height; }

    /** In-place forward transform of an interleaved complex array of length 2 w h. */
    public void forward(float[] interleaved) {
        checkLength(interleaved);
        fft.complexForward(interleaved);
    }

    /** In-place inverse transform, scaled by 1/(w h). */
    public void inverse(float[] interleaved) {
        checkLength(interleaved);
        fft.complexInverse(interleaved, true);
    }

    private void checkLength(float[] a) {
        if (a.length != 2 * width * height)
            throw new IllegalArgumentException("array of " + a.length + " floats for a " + width + "x" + height + " complex FFT");
    }

    /** Interleaved complex copy of a real image. */
    public static float[] toComplex(float[] real) {
        float[] c = new float[2 * real.length];
        for (int i = 0; i < real.length; i++) c[2 * i] = real[i];
        return c;
    }

    /** Signed frequency index of FFT bin i on an axis of n bins: 0, 1, ..., n/2-1, -n/2, ..., -1 (n even). */
    public static int signedIndex(int i, int n) { return i < (n + 1) / 2 ? i : i - n; }

    /** FFT bin of a signed frequency index, wrapped into 0..n-1. */
    public static int binOf(int signed, int n) { return ((signed % n) + n) % n; }

    /**
     * The smallest size at least n whose only prime factors are 2, 3 and 5 (fast for JTransforms),
     * and even, so the frequency grid has a Nyquist bin.
     */
    public static int smoothSize(int n) {
        for (int m = Math.max(2, n); ; m++) {
            if ((m & 1) != 0) continue;
            int r = m;
            for (int p : new int[] {2, 3, 5}) while (r % p == 0) r /= p;
            if (r == 1) return m;
        }
    }
}
