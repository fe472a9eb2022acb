package org.lagsim.fourier;

import org.jtransforms.fft.FloatFFT_1D;

import java.util.Arrays;
import java.util.Map;
import java.util.stream.IntStream;

/**
 * The inverse transform of an n x m spectrum zero-padded to 2n x 2m (as
 * {@link Spectra#zeroPadToDouble} then {@link Fft2D#inverse}: the same image sampled at half-pixel
 * spacing), without the padded array. Only the columns that hold a non-zero bin are transformed
 * (a band limited by the OTF leaves out the padding half and more), and the rows are handed to
 * the caller in strips of {@link #STRIP} rows as they are made, so a caller that only reduces them
 * (a correlation sum) never stores the 2x image. Columns and strips run in parallel; every strip is
 * made by one thread in row order, so what a caller sums per strip does not depend on the threads.
 */
public final class DoubleGridInverse {
    /** Rows per strip handed to the sink. */
    public static final int STRIP = 16;

    /** Receives rows y0 .. y0 + count - 1 of the 2x image, interleaved complex, row r at buf[r * 4n ...]. */
    public interface RowSink {
        void rows(int y0, int count, float[] buf);
    }

    /** Per-thread 1D plans, the most recent sizes only (a long Fiji session sees many sizes). */
    private static final ThreadLocal<Map<Integer, FloatFFT_1D>> PLANS = ThreadLocal.withInitial(Fft2D::recentSizes);

    private DoubleGridInverse() {}

    private static FloatFFT_1D plan(int length) { return PLANS.get().computeIfAbsent(length, FloatFFT_1D::new); }

    /** Inverse of the zero-padded spectrum (scaled by 1 / (4 n m) as {@link Fft2D#inverse}), rows to the sink strip by strip. */
    public static void inverse(float[] spec, int n, int m, RowSink sink) {
        int n2 = 2 * n, m2 = 2 * m;
        int[] cols = nonZeroColumns(spec, n, m);
        float[][] col = new float[cols.length][];
        IntStream.range(0, cols.length).parallel().forEach(c -> {
            int u = cols[c];
            float[] a = new float[2 * m2];
            for (int v = 0; v < m; v++) {
                int d = 2 * Fft2D.binOf(Fft2D.signedIndex(v, m), m2), s = 2 * (v * n + u);
                a[d] = spec[s];
                a[d + 1] = spec[s + 1];
            }
            plan(m2).complexInverse(a, true);
            col[c] = a;
        });
        int[] dest = new int[cols.length];
        for (int c = 0; c < cols.length; c++) dest[c] = 2 * Fft2D.binOf(Fft2D.signedIndex(cols[c], n), n2);
        int strips = (m2 + STRIP - 1) / STRIP;
        IntStream.range(0, strips).parallel().forEach(s -> {
            int y0 = s * STRIP, count = Math.min(STRIP, m2 - y0), rowFloats = 2 * n2;
            float[] buf = new float[count * rowFloats];
            for (int c = 0; c < cols.length; c++) {
                float[] a = col[c];
                int d = dest[c];
                for (int r = 0; r < count; r++) {
                    buf[r * rowFloats + d] = a[2 * (y0 + r)];
                    buf[r * rowFloats + d + 1] = a[2 * (y0 + r) + 1];
                }
            }
            FloatFFT_1D rows = plan(n2);
            for (int r = 0; r < count; r++) rows.complexInverse(buf, r * rowFloats, true);
            sink.rows(y0, count, buf);
        });
    }

    /** The whole 2x image (2n x 2m interleaved complex), as {@link Spectra#zeroPadToDouble} then {@link Fft2D#inverse}. */
    public static float[] inverse(float[] spec, int n, int m) {
        float[] out = new float[8 * n * m];
        inverse(spec, n, m, (y0, count, buf) -> System.arraycopy(buf, 0, out, y0 * 4 * n, count * 4 * n));
        return out;
    }

    private static int[] nonZeroColumns(float[] spec, int n, int m) {
        boolean[] any = new boolean[n];
        for (int v = 0; v < m; v++)
            for (int u = 0; u < n; u++) {
                int s = 2 * (v * n + u);
                if (spec[s] != 0 || spec[s + 1] != 0) any[u] = true;
            }
        int[] cols = new int[n];
        int k = 0;
        for (int u = 0; u < n; u++) if (any[u]) cols[k++] = u;
        return Arrays.copyOf(cols, k);
    }
}
