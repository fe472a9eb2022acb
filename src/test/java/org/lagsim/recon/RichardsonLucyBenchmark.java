package org.lagsim.recon;

import org.lagsim.optics.Optics;

import java.util.Arrays;
import java.util.Locale;

/**
 * Prints the median time of RL deconvolution (5 steps) on one thread for the sizes a
 * reconstruction uses: raw planes (RL in) at 256 and 512 px, the 2x output (RL out) at 512 and
 * 1024 px. Not a test; run: java -cp target/test-classes:target/classes:&lt;deps&gt; org.lagsim.recon.RichardsonLucyBenchmark
 */
public final class RichardsonLucyBenchmark {
    private RichardsonLucyBenchmark() {}

    public static void main(String[] args) {
        int steps = args.length > 0 ? Integer.parseInt(args[0]) : 5;
        Optics optics = new Optics(1.49, 525, 65);
        for (int size : new int[] {256, 512, 1000, 1024}) {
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
    }
}
