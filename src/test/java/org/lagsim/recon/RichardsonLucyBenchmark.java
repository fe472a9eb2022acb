package org.lagsim.recon;

import org.lagsim.optics.Optics;

import java.util.Arrays;
import java.util.Locale;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;

/**
 * Prints the median time of RL deconvolution (5 steps) on one thread: at 256, 512 and 1024 px,
 * and at the sizes the plan uses for a 512 px field (raw planes padded to paddedSize(512) for RL
 * in, twice that for RL out); then RL in for a whole padded 512 frame (9 planes) on 1 and 2 threads. Not a test; run: java -cp target/test-classes:target/classes:&lt;deps&gt; org.lagsim.recon.RichardsonLucyBenchmark
 */
public final class RichardsonLucyBenchmark {
    private RichardsonLucyBenchmark() {}

    public static void main(String[] args) throws Exception {
        int steps = args.length > 0 ? Integer.parseInt(args[0]) : 5;
        Optics optics = new Optics(1.49, 525, 65);
        int padded = org.lagsim.fourier.Spectra.paddedSize(512);
        for (int size : new int[] {256, 512, padded, 1024, 2 * padded}) {
            float[] otf = FilterFixtures.otfGrid(optics, size, size);
            float[] data = FilterFixtures.convolve(FilterFixtures.beads(size, size, size, 1), otf, size, size);
            for (int i = 0; i < data.length; i++) data[i] += 5;
            RichardsonLucy rl = new RichardsonLucy(size, size, otf);
            int reps = size <= 512 ? 40 : 12;
            for (int i = 0; i < 5; i++) rl.deconvolve(data, steps);
            long[] t = new long[reps];
            for (int i = 0; i < reps; i++) {
                long t0 = System.nanoTime();
                rl.deconvolve(data, steps);
                t[i] = System.nanoTime() - t0;
            }
            Arrays.sort(t);
            System.out.printf(Locale.ROOT, "RL %d steps, %dx%d, 1 thread: median %.1f ms (min %.1f ms)%n",
                    steps, size, size, t[reps / 2] / 1e6, t[0] / 1e6);
        }
        int size = padded;
        float[] otf = FilterFixtures.otfGrid(optics, size, size);
        RichardsonLucy rl = new RichardsonLucy(size, size, otf);
        float[][] planes = new float[9][];
        for (int i = 0; i < 9; i++) planes[i] = FilterFixtures.convolve(FilterFixtures.beads(size, size, size, 2 + i), otf, size, size);
        for (int threads : new int[] {1, 2}) {
            ExecutorService pool = Executors.newFixedThreadPool(threads);
            long[] t = new long[9];
            for (int r = 0; r < t.length + 2; r++) {
                long t0 = System.nanoTime();
                Future<?>[] f = new Future<?>[9];
                for (int i = 0; i < 9; i++) {
                    float[] p = planes[i];
                    f[i] = pool.submit(() -> rl.deconvolve(p, steps));
                }
                for (Future<?> x : f) x.get();
                if (r >= 2) t[r - 2] = System.nanoTime() - t0;
            }
            pool.shutdown();
            Arrays.sort(t);
            System.out.printf(Locale.ROOT, "RL in, 9 planes of %dx%d, %d steps, %d thread(s): median %.0f ms per frame%n", size, size, steps, threads, t[t.length / 2] / 1e6);
        }
    }
}
