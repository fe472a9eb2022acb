package org.lagsim.cli;

import org.jtransforms.fft.FloatFFT_2D;
import pl.edu.icm.jlargearrays.ConcurrencyUtils;

import java.lang.management.ManagementFactory;
import java.util.Arrays;
import java.util.Locale;
import java.util.Random;

/**
 * What the benchmark measures with: repeated wall times, the FFT unit every time is divided by,
 * heap held after a collection, bytes allocated by a thread, and the system load.
 */
final class Measure {
    private Measure() {}

    /** A measured quantity: sorted wall times of the timed runs, in ms. */
    static final class Times {
        final double[] sorted;

        Times(double[] ms) {
            sorted = ms.clone();
            Arrays.sort(sorted);
        }

        double median() {
            int n = sorted.length;
            return n % 2 == 1 ? sorted[n / 2] : (sorted[n / 2 - 1] + sorted[n / 2]) / 2;
        }

        double min() { return sorted[0]; }
        double max() { return sorted[sorted.length - 1]; }
        int runs() { return sorted.length; }

        Times scaled(double f) {
            double[] s = sorted.clone();
            for (int i = 0; i < s.length; i++) s[i] *= f;
            return new Times(s);
        }
    }

    /** Wall times in ms of the timed runs after the untimed warm-up runs. */
    static Times time(int warmup, int reps, Runnable r) {
        for (int i = 0; i < warmup; i++) r.run();
        double[] t = new double[reps];
        for (int i = 0; i < reps; i++) {
            long t0 = System.nanoTime();
            r.run();
            t[i] = (System.nanoTime() - t0) / 1e6;
        }
        return new Times(t);
    }

    /**
     * Process CPU times in ms per run after the warm-up runs (all of this process's
     * threads, the garbage collector's and the compiler's included): on a loaded machine a
     * measure that wall times cannot give.
     */
    static Times cpuTime(int warmup, int reps, Runnable r) {
        for (int i = 0; i < warmup; i++) r.run();
        // The operating system counts CPU time in ticks of about 10 ms: each value is the mean of 10 runs.
        int inner = 10;
        double[] t = new double[reps];
        for (int i = 0; i < reps; i++) {
            long c0 = processCpuNanos();
            for (int k = 0; k < inner; k++) r.run();
            t[i] = (processCpuNanos() - c0) / 1e6 / inner;
        }
        return new Times(t);
    }

    /**
     * The unit of every ratio: one complex 1024 x 1024 JTransforms FloatFFT_2D forward transform on
     * one thread, the basic cost of a 2x-sampled reconstruction, timed in the same run so that the
     * machine's speed and load cancel out of the ratios.
     */
    static Times fftUnit(int reps) {
        int threads = ConcurrencyUtils.getNumberOfThreads();
        ConcurrencyUtils.setNumberOfThreads(1);
        try {
            FloatFFT_2D fft = new FloatFFT_2D(1024, 1024);
            float[] data = new float[2 * 1024 * 1024];
            Random r = new Random(1);
            for (int i = 0; i < data.length; i++) data[i] = r.nextFloat();
            float[] work = new float[data.length];
            for (int i = 0; i < 3; i++) {
                System.arraycopy(data, 0, work, 0, data.length);
                fft.complexForward(work);
            }
            double[] t = new double[reps];
            for (int i = 0; i < reps; i++) {
                System.arraycopy(data, 0, work, 0, data.length);
                long t0 = System.nanoTime();
                fft.complexForward(work);
                t[i] = (System.nanoTime() - t0) / 1e6;
            }
            return new Times(t);
        } finally {
            ConcurrencyUtils.setNumberOfThreads(threads);
        }
    }

    /** Heap in use after full collections: what the objects alive at this point hold. */
    static long usedHeapAfterGc() {
        Runtime rt = Runtime.getRuntime();
        for (int i = 0; i < 3; i++) {
            System.gc();
            try { Thread.sleep(30); } catch (InterruptedException e) { Thread.currentThread().interrupt(); }
        }
        return rt.totalMemory() - rt.freeMemory();
    }

    /** Bytes allocated so far by the calling thread (HotSpot), or -1 where the JVM cannot tell. */
    static long allocatedByThisThread() {
        java.lang.management.ThreadMXBean b = ManagementFactory.getThreadMXBean();
        if (b instanceof com.sun.management.ThreadMXBean)
            return ((com.sun.management.ThreadMXBean) b).getThreadAllocatedBytes(Thread.currentThread().getId());
        return -1;
    }

    /** CPU time of this whole process (all threads) in ns, or -1 where the JVM cannot tell. */
    static long processCpuNanos() {
        java.lang.management.OperatingSystemMXBean b = ManagementFactory.getOperatingSystemMXBean();
        return b instanceof com.sun.management.OperatingSystemMXBean ? ((com.sun.management.OperatingSystemMXBean) b).getProcessCpuTime() : -1;
    }

    /** Other processes share the cores: a load above zero means the timings are pessimistic. */
    static String load(String when) {
        double l = ManagementFactory.getOperatingSystemMXBean().getSystemLoadAverage();
        return l < 0 ? "system load average unknown" : String.format(Locale.ROOT,
                "system load average at %s: %.2f on %d cores (timings are only clean when other work is near 0)", when, l,
                Runtime.getRuntime().availableProcessors());
    }
}
