package org.lagsim.fourier;

import org.junit.jupiter.api.Test;

import java.util.Random;
import java.util.stream.IntStream;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;

/** Parallel frames and angles rely on transforms of the same size running at once in several threads. */
class FftThreadSafetyTest {
    @Test
    void concurrentTransformsOfOneSizeGiveTheSequentialResult() {
        int n = 256;
        float[][] in = new float[16][];
        Random r = new Random(3);
        for (int i = 0; i < in.length; i++) {
            in[i] = new float[2 * n * n];
            for (int j = 0; j < in[i].length; j++) in[i][j] = r.nextFloat();
        }
        float[][] seq = new float[in.length][];
        for (int i = 0; i < in.length; i++) { seq[i] = in[i].clone(); Fft2D.of(n, n).forward(seq[i]); }
        for (int rep = 0; rep < 5; rep++) {
            float[][] par = new float[in.length][];
            IntStream.range(0, in.length).parallel().forEach(i -> { par[i] = in[i].clone(); Fft2D.of(n, n).forward(par[i]); });
            for (int i = 0; i < in.length; i++) assertArrayEquals(seq[i], par[i], "transform " + i + " in repetition " + rep);
        }
    }
}
