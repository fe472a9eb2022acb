package org.lagsim.recon;

import org.lagsim.fourier.BorderSmoothing;
import org.lagsim.fourier.Fft2D;
import org.lagsim.fourier.RowColumnFft;
import org.lagsim.fourier.Spectra;
import org.lagsim.model.AngleParameters;
import org.lagsim.model.BandSeparation;
import org.lagsim.model.FrameCheck;
import org.lagsim.model.IlluminationParameters;
import org.lagsim.model.SimFrame;

import java.util.Arrays;
import java.util.concurrent.ConcurrentLinkedQueue;
import java.util.stream.IntStream;

/**
 * The per-frame work of a {@link ReconstructionPlan}, arranged so that it costs little more than
 * its transforms: per angle one complex transform of the raw grid, one real transform for the
 * zero-order bands, one complex-to-real transform of the 2x grid, and no full-size allocation.
 *
 * <p>Per angle, one pass over the rows separates the +1 band from the raw planes (background,
 * equal angle totals and the separation are one set of coefficients), smooths the row's border,
 * multiplies the x part of the sub-bin phase ramp and transforms the row while it is in cache; only
 * the columns that hold band content move on, tile by tile, into column-major storage. There the
 * y part of the border smoothing and of the ramp follow column by column (both parts are linear and
 * act on one axis each, so the order does not matter), each column is transformed and added
 * straight onto the half spectrum of the 2x grid, with weights that already include the OTF, the
 * modulation, the output filter and every scale factor; the -1 band is the conjugate of the +1
 * band at the mirrored frequency, so each +1 bin lands once on the stored half, once more on its
 * two self-mirrored columns. The half spectrum, kept column-major too, goes back to real space
 * through the columns that hold content and a real inverse per output row. The results are those of the plain path (separate steps,
 * full complex transforms) to float rounding, which ResultsUnchangedTest checks.
 *
 * <p>Work buffers belong to the plan, one set per thread that is reconstructing at the moment,
 * and are reused frame after frame.
 */
final class FramePath {
    private final int width, height, wp, hp, w2, h2, half2;
    private final int nA;
    private final BorderSmoothing smoothing;
    private final float[][] sepZero, sepRe, sepIm;   // per angle, per phase
    private final float[][] rampX, rampY;             // per angle: exp(-2 pi i d x / wp), exp(-2 pi i d y / hp), interleaved
    private final Scatter[] plus;                     // per angle
    private final Scatter zero;
    private final int[] fineColumns;                  // 2x half-spectrum columns that receive anything, in storage order
    private final int rawColumnFloats, fineColumnFloats;
    private final RichardsonLucy rlIn, rlOut;
    private final int rlSteps;
    private final ConcurrentLinkedQueue<Work> idle = new ConcurrentLinkedQueue<>();

    /**
     * Raw-grid bins, by transformed column, added onto the 2x half spectrum: the columns cols[j]
     * (stored as column j) and their entries, for the +1 band and, for the -1 band, conjugated.
     */
    private static final class Scatter {
        final int[] cols;
        final Entries direct, conj;

        Scatter(int[] cols, Entries direct, Entries conj) {
            this.cols = cols;
            this.direct = direct;
            this.conj = conj;
        }
    }

    /**
     * For stored column j, entries start[j] .. start[j+1] take the value at float offset row[k] of
     * the column times weight[k] to float offset dst[k] of the spectrum storage.
     */
    private static final class Entries {
        final int[] start, row, dst;
        final float[] weight;

        Entries(int[] start, int[] row, int[] dst, float[] weight) {
            this.start = start;
            this.row = row;
            this.dst = dst;
            this.weight = weight;
        }
    }

    /** Growing entry lists while a scatter table is built, column by column. */
    private static final class Builder {
        int[] start, row = new int[1024], dst = new int[1024];
        float[] weight = new float[1024];
        int n;

        Builder(int maxColumns) { start = new int[maxColumns + 1]; }

        /** Marks where column j's entries begin. */
        void column(int j) { start[j] = n; }

        void add(int r, int d, float w) {
            if (n == row.length) {
                row = Arrays.copyOf(row, 2 * n);
                dst = Arrays.copyOf(dst, 2 * n);
                weight = Arrays.copyOf(weight, 2 * n);
            }
            row[n] = r;
            dst[n] = d;
            weight[n++] = w;
        }

        Entries build(int columns) {
            start[columns] = n;
            return new Entries(Arrays.copyOf(start, columns + 1), Arrays.copyOf(row, n), Arrays.copyOf(dst, n), Arrays.copyOf(weight, n));
        }
    }

    /**
     * @param filter the plan's output filter on the 2x grid (FFT order); only read here
     * @param bandOtf per angle the weighted OTF at each ramped raw bin (v wp + u), last the zero
     *     bands' (see {@link #zeroOtf}); entries that are null are computed and filled in, so
     *     that a plan on other filter settings with the same band weights can reuse them
     */
    FramePath(ReconstructionPlan plan, float[] filter, RichardsonLucy rlIn, RichardsonLucy rlOut, float[][] bandOtf) {
        width = plan.width();
        height = plan.height();
        wp = Spectra.paddedSize(width);
        hp = Spectra.paddedSize(height);
        w2 = 2 * wp;
        h2 = 2 * hp;
        half2 = w2 / 2 + 1;
        this.rlIn = rlIn;
        this.rlOut = rlOut;
        this.rlSteps = plan.filters().rlSteps();
        smoothing = new BorderSmoothing(width, height, wp, hp);
        IlluminationParameters params = plan.parameters();
        nA = params.nAngles();
        sepZero = new float[nA][];
        sepRe = new float[nA][];
        sepIm = new float[nA][];
        rampX = new float[nA][];
        rampY = new float[nA][];
        plus = new Scatter[nA];
        rawColumnFloats = RowColumnFft.columnFloats(hp);
        fineColumnFloats = RowColumnFft.columnFloats(h2);
        // The plain path's 2x inverse divided by w2 h2 and took 4 times the filtered spectrum to come
        // back to the units of one raw image; here only the row inverse scales (by 1 / w2).
        double scale = 4.0 / h2;
        for (int a = 0; a < nA; a++) {
            AngleParameters ap = params.angle(a);
            BandSeparation sep = BandSeparation.forPhases(ap.phases());
            int nP = ap.nPhases();
            sepZero[a] = new float[nP];
            sepRe[a] = new float[nP];
            sepIm[a] = new float[nP];
            for (int p = 0; p < nP; p++) {
                sepZero[a][p] = (float) sep.zero(p);
                sepRe[a][p] = (float) sep.plusRe(p);
                sepIm[a][p] = (float) sep.plusIm(p);
            }
        }
        // The tables of the angles are independent; building them is most of a plan's cost. The
        // band OTFs do not depend on the output filter: a plan for other filter settings reuses them.
        IntStream.range(0, nA + 1).parallel().forEach(a -> {
            if (a == nA) {
                if (bandOtf[nA] == null) bandOtf[nA] = zeroOtf(plan);
                return;
            }
            AngleParameters ap = params.angle(a);
            double kxBins = ap.kx() * wp, kyBins = ap.ky() * hp;
            int ix = (int) Math.round(kxBins), iy = (int) Math.round(kyBins);
            double dx = kxBins - ix, dy = kyBins - iy;
            rampX[a] = ramp(dx, wp);
            rampY[a] = ramp(dy, hp);
            if (bandOtf[a] == null) bandOtf[a] = plusOtf(plan, dx, dy);
            plus[a] = plusScatter(bandOtf[a], filter, ap.modulation() / 2, ix, iy, scale);
        });
        zero = zeroScatter(bandOtf[nA], filter, scale);
        boolean[] used = new boolean[half2];
        for (Scatter sc : plus) { markUsed(sc.direct.dst, used); markUsed(sc.conj.dst, used); }
        markUsed(zero.direct.dst, used);
        int n = 0;
        for (boolean u : used) if (u) n++;
        fineColumns = new int[n];
        int[] slot = new int[half2];
        n = 0;
        for (int u = 0; u < half2; u++) if (used[u]) { slot[u] = n; fineColumns[n++] = u; }
        // The builders addressed the spectrum by (column, row); storage keeps only the used columns.
        for (Scatter sc : plus) { toStorage(sc.direct.dst, slot); toStorage(sc.conj.dst, slot); }
        toStorage(zero.direct.dst, slot);
    }

    private void markUsed(int[] dst, boolean[] used) {
        for (int d : dst) used[d % half2] = true;
    }

    /** Complex index v half2 + u (2x bin) to float offset in column-major storage of the used columns. */
    private void toStorage(int[] dst, int[] slot) {
        for (int k = 0; k < dst.length; k++) dst[k] = slot[dst[k] % half2] * fineColumnFloats + 2 * (dst[k] / half2);
    }

    /** exp(-2 pi i d t / n) for t &lt; n, interleaved. */
    private static float[] ramp(double d, int n) {
        float[] r = new float[2 * n];
        for (int t = 0; t < n; t++) {
            double ph = -2 * Math.PI * d * t / n;
            r[2 * t] = (float) Math.cos(ph);
            r[2 * t + 1] = (float) Math.sin(ph);
        }
        return r;
    }

    /** Symmetric part of the output filter at 2x bin (u, v): the real output keeps only that. */
    private float symmetricFilter(float[] filter, int u, int v) {
        int mu = (w2 - u) % w2, mv = (h2 - v) % h2;
        return 0.5f * (filter[v * w2 + u] + filter[mv * w2 + mu]);
    }

    /**
     * The +1 band of one angle: the ramped band at raw bin f' holds detection frequency f' + delta
     * and belongs at output f' - K (K the whole-bin part of k); its weight is conj(OTF) / (m/2).
     */
    private Scatter plusScatter(float[] otf, float[] filter, double mu, int ix, int iy, double scale) {
        Builder direct = new Builder(wp), conj = new Builder(wp);
        int[] cols = new int[wp];
        int nc = 0;
        for (int u = 0; u < wp; u++) {
            int du = Fft2D.binOf(Fft2D.signedIndex(u, wp) - ix, w2);
            int before = direct.n + conj.n;
            direct.column(nc);
            conj.column(nc);
            for (int v = 0; v < hp; v++) {
                double o = otf[v * wp + u];
                if (o == 0) continue;
                int dv = Fft2D.binOf(Fft2D.signedIndex(v, hp) - iy, h2);
                float w = (float) (o / mu * scale * symmetricFilter(filter, du, dv));
                if (w == 0) continue;
                if (du <= w2 / 2) direct.add(2 * v, dv * half2 + du, w);
                if (du == 0 || du >= w2 / 2) conj.add(2 * v, ((h2 - dv) % h2) * half2 + (w2 - du) % w2, w);
            }
            if (direct.n + conj.n > before) cols[nc++] = u;
        }
        return new Scatter(Arrays.copyOf(cols, nc), direct.build(nc), conj.build(nc));
    }

    /**
     * The zero-order bands, from the half spectrum of their real sum (raw columns 0 .. wp/2). The
     * plain path placed raw bin (su, sv), su in [-wp/2, wp/2), sv in [-hp/2, hp/2), at 2x bin
     * (su, sv) and kept the real part of the inverse, i.e. the Hermitian part of the spectrum: a
     * bin whose mirror was placed too gets its value, one on the raw Nyquist lines (whose mirror
     * was not placed) half of it, and so does its mirror.
     */
    private Scatter zeroScatter(float[] otf, float[] filter, double scale) {
        int halfRaw = wp / 2;
        Builder b = new Builder(halfRaw + 1);
        int[] cols = new int[halfRaw + 1];
        int nc = 0;
        for (int u = 0; u <= halfRaw; u++) {
            int before = b.n;
            b.column(nc);
            for (int gv = -hp / 2; gv <= hp / 2; gv++) {
                double o = otf[(gv + hp / 2) * (halfRaw + 1) + u];
                if (o == 0) continue;
                double placed = (u <= halfRaw - 1 && gv <= hp / 2 - 1 ? 1 : 0) + (gv >= -hp / 2 + 1 ? 1 : 0);
                int dv = Fft2D.binOf(gv, h2);
                float w = (float) (o * placed / 2 * scale * symmetricFilter(filter, u, dv));
                if (w == 0) continue;
                b.add(2 * Fft2D.binOf(gv, hp), dv * half2 + u, w);
            }
            if (b.n > before) cols[nc++] = u;
        }
        return new Scatter(Arrays.copyOf(cols, nc), b.build(nc), null);
    }

    /** The weighted OTF of one angle's +1 band at each raw bin (v wp + u), ramped: detection frequency f' + delta. */
    private float[] plusOtf(ReconstructionPlan plan, double dx, double dy) {
        float[] otf = new float[wp * hp];
        for (int u = 0; u < wp; u++) {
            double fx = Spectra.frequency(u, wp) + dx / wp;
            for (int v = 0; v < hp; v++) otf[v * wp + u] = (float) plan.weightedOtf(fx, Spectra.frequency(v, hp) + dy / hp);
        }
        return otf;
    }

    /** The weighted OTF of the zero-order bands at raw column u &lt;= wp / 2 and signed row gv in [-hp/2, hp/2], at (gv + hp/2) (wp/2 + 1) + u. */
    private float[] zeroOtf(ReconstructionPlan plan) {
        int halfRaw = wp / 2;
        float[] otf = new float[(hp + 1) * (halfRaw + 1)];
        for (int gv = -hp / 2; gv <= hp / 2; gv++)
            for (int u = 0; u <= halfRaw; u++) otf[(gv + hp / 2) * (halfRaw + 1) + u] = (float) plan.weightedOtf(u / (double) wp, gv / (double) hp);
        return otf;
    }

    /** One thread's buffers. */
    private final class Work {
        final RowColumnFft raw = new RowColumnFft(wp, hp), fine = new RowColumnFft(w2, h2);
        final float[] rawTile = new float[RowColumnFft.TILE * 2 * wp];
        final float[] fineTile = new float[RowColumnFft.TILE * fine.halfRowFloats()];
        final float[] columns = new float[maxColumns() * rawColumnFloats];
        final float[] zeroField = new float[wp * hp];
        final float[] spectrum = new float[fineColumns.length * fineColumnFloats];
        final float[][] planes;
        final float[] full = rlOut == null ? null : new float[w2 * h2];
        final double[] angleSums = new double[nA];

        Work(int nP) {
            planes = rlIn == null ? null : new float[nP][wp * hp];
        }
    }

    private int maxColumns() {
        int m = zero.cols.length;
        for (Scatter s : plus) m = Math.max(m, s.cols.length);
        return m;
    }

    /** Reconstructs one checked frame into out (2 width x 2 height). Thread-safe. */
    void reconstruct(SimFrame frame, double background, float[] out) {
        Work w = idle.poll();
        if (w == null || w.planes != null && w.planes.length != frame.nPhases()) w = new Work(frame.nPhases());
        run(w, frame, (float) background, out);
        // Only a frame that finished leaves the spectrum zeroed for the next one.
        idle.offer(w);
    }

    private void run(Work w, SimFrame frame, float bg, float[] out) {
        int nP = frame.nPhases();
        double mean = 0;
        for (int a = 0; a < nA; a++) {
            double s = 0;
            for (int p = 0; p < nP; p++) s += sum(frame.plane(a, p), width, height) - (double) bg * width * height;
            w.angleSums[a] = s;
            mean += s / nA;
        }
        // One NaN pixel spreads over the whole spectrum: refuse it (the sums above already saw every pixel).
        if (!Double.isFinite(mean)) FrameCheck.requireFinite(frame, FrameCheck.Position.NONE);
        boolean smooth = rlIn == null;
        int sw = smooth ? width : wp, sh = smooth ? height : hp;
        float[][] src = new float[nP][];
        for (int a = 0; a < nA; a++) {
            double sa = w.angleSums[a];
            // Equal totals for every angle: bleaching and laser drift between angles would leak into the bands.
            float scale = sa > 0 && mean > 0 ? (float) (mean / sa) : 1f;
            float srcBg = bg;
            for (int p = 0; p < nP; p++) {
                if (smooth) {
                    src[p] = frame.plane(a, p);
                    continue;
                }
                padded(frame.plane(a, p), bg, w.planes[p]);
                rlIn.deconvolveInPlace(w.planes[p], rlSteps);
                src[p] = w.planes[p];
                srcBg = 0;
            }
            separateRows(w, a, src, srcBg, sw, sh, scale, a == 0);
            transformAndScatter(w, plus[a], rampY[a], smooth);
        }
        zeroRows(w, sw, sh, smooth);
        transformAndScatter(w, zero, null, smooth);
        toRealSpace(w, out);
    }

    /** Sum of an image: per row in float with eight partial sums (no chain of dependent adds), rows in double. */
    private static double sum(float[] img, int w, int h) {
        double total = 0;
        for (int y = 0; y < h; y++) {
            float s0 = 0, s1 = 0, s2 = 0, s3 = 0, s4 = 0, s5 = 0, s6 = 0, s7 = 0;
            int o = y * w, x = 0;
            for (; x + 8 <= w; x += 8) {
                s0 += img[o + x];
                s1 += img[o + x + 1];
                s2 += img[o + x + 2];
                s3 += img[o + x + 3];
                s4 += img[o + x + 4];
                s5 += img[o + x + 5];
                s6 += img[o + x + 6];
                s7 += img[o + x + 7];
            }
            for (; x < w; x++) s0 += img[o + x];
            total += (double) (s0 + s1 + s2 + s3) + (double) (s4 + s5 + s6 + s7);
        }
        return total;
    }

    /** The plane minus the background on the padded grid with smooth borders. */
    private void padded(float[] plane, float bg, float[] dst) {
        for (int y = 0; y < height; y++) {
            int s = y * width, d = y * wp;
            for (int x = 0; x < width; x++) dst[d + x] = plane[s + x] - bg;
            smoothing.row(dst, d, 1);
        }
        smoothing.columns(dst, wp, wp);
    }

    /**
     * The row pass of one angle, from planes of sw x sh pixels: the +1 band, ramped and
     * row-transformed, into column-major storage (its used columns), and the zero-order band
     * added to the zero field.
     */
    private void separateRows(Work w, int a, float[][] src, float bg, int sw, int sh, float scale, boolean first) {
        float[] tile = w.rawTile, z = w.zeroField, rx = rampX[a];
        int nP = src.length, rowFloats = 2 * wp;
        boolean smooth = rlIn == null;
        for (int y0 = 0; y0 < sh; y0 += RowColumnFft.TILE) {
            int count = Math.min(RowColumnFft.TILE, sh - y0);
            for (int r = 0; r < count; r++) {
                int y = y0 + r, bo = r * rowFloats, zo = y * wp, so = y * sw;
                for (int p = 0; p < nP; p++)
                    separateLine(src[p], so, bg, scale * sepRe[a][p], scale * sepIm[a][p], scale * sepZero[a][p], sw, tile, bo, p == 0, z, zo, p == 0 && first);
                if (smooth) {
                    smoothing.row(tile, bo, 2);
                    smoothing.row(tile, bo + 1, 2);
                }
                multiply(tile, bo, rx, wp);
                w.raw.rowForward(tile, bo);
            }
            w.raw.rowsToColumns(tile, rowFloats, count, y0, plus[a].cols, w.columns);
        }
    }

    /** The row pass of the zero-order bands: real transforms into column-major storage. */
    private void zeroRows(Work w, int sw, int sh, boolean smooth) {
        float[] tile = w.rawTile, z = w.zeroField;
        int rowFloats = w.raw.halfRowFloats();
        for (int y0 = 0; y0 < sh; y0 += RowColumnFft.TILE) {
            int count = Math.min(RowColumnFft.TILE, sh - y0);
            for (int r = 0; r < count; r++) {
                int o = r * rowFloats;
                System.arraycopy(z, (y0 + r) * wp, tile, o, sw);
                if (smooth) smoothing.row(tile, o, 1);
                w.raw.realRowForward(tile, o);
            }
            w.raw.rowsToColumns(tile, rowFloats, count, y0, zero.cols, w.columns);
        }
    }

    /**
     * The column pass of a band in column-major storage: y part of the border smoothing and of
     * the ramp (when given), transform, and addition onto the 2x half spectrum.
     */
    private void transformAndScatter(Work w, Scatter s, float[] ry, boolean smooth) {
        float[] spec = w.spectrum, cm = w.columns;
        for (int j = 0; j < s.cols.length; j++) {
            int base = j * rawColumnFloats;
            if (smooth) {
                smoothing.column(cm, base, 2);
                smoothing.column(cm, base + 1, 2);
            }
            if (ry != null) multiply(cm, base, ry, hp);
            w.raw.columnForward(cm, base);
            scatter(cm, base, j, s.direct, spec, 1);
            if (s.conj != null) scatter(cm, base, j, s.conj, spec, -1);
        }
    }

    /**
     * One raw row of one phase into the row of the +1 band (complex, at tile[bo]) and of the zero
     * band (at z[zo]), added to them or, when asked, replacing them. Small methods like this one
     * are compiled soon after a process starts; long loops inside a large method wait for it.
     */
    private static void separateLine(float[] d, int so, float bg, float cr, float ci, float cz, int n,
                                     float[] tile, int bo, boolean newBand, float[] z, int zo, boolean newZero) {
        if (newBand && newZero) {
            for (int x = 0; x < n; x++) {
                float v = d[so + x] - bg;
                tile[bo + 2 * x] = cr * v;
                tile[bo + 2 * x + 1] = ci * v;
                z[zo + x] = cz * v;
            }
        } else if (newBand) {
            for (int x = 0; x < n; x++) {
                float v = d[so + x] - bg;
                tile[bo + 2 * x] = cr * v;
                tile[bo + 2 * x + 1] = ci * v;
                z[zo + x] += cz * v;
            }
        } else {
            for (int x = 0; x < n; x++) {
                float v = d[so + x] - bg;
                tile[bo + 2 * x] += cr * v;
                tile[bo + 2 * x + 1] += ci * v;
                z[zo + x] += cz * v;
            }
        }
    }

    /** n complex values from a[o] times the complex factors f (interleaved). */
    private static void multiply(float[] a, int o, float[] f, int n) {
        for (int t = 0; t < n; t++) {
            int i = o + 2 * t;
            float br = a[i], bi = a[i + 1], fr = f[2 * t], fi = f[2 * t + 1];
            a[i] = br * fr - bi * fi;
            a[i + 1] = br * fi + bi * fr;
        }
    }

    /** The entries of stored column j, transformed at src[base], onto the spectrum, conjugated when sign is -1. */
    private static void scatter(float[] src, int base, int j, Entries e, float[] spec, float sign) {
        int[] row = e.row, dst = e.dst;
        float[] wt = e.weight;
        for (int k = e.start[j], to = e.start[j + 1]; k < to; k++) {
            int i = base + row[k], t = dst[k];
            spec[t] += wt[k] * src[i];
            spec[t + 1] += sign * wt[k] * src[i + 1];
        }
    }

    /**
     * The 2x half spectrum back to real space (its columns with content, then a real inverse per
     * row), RL out, and the crop to the output; leaves the spectrum zeroed.
     */
    private void toRealSpace(Work w, float[] out) {
        float[] spec = w.spectrum, tile = w.fineTile;
        RowColumnFft fft = w.fine;
        for (int j = 0; j < fineColumns.length; j++) fft.columnInverse(spec, j * fineColumnFloats);
        int rowFloats = fft.halfRowFloats(), ow = 2 * width, oh = 2 * height;
        int rows = rlOut != null ? h2 : oh;
        for (int y0 = 0; y0 < rows; y0 += RowColumnFft.TILE) {
            int count = Math.min(RowColumnFft.TILE, rows - y0);
            // Reading the spectrum also zeroes it for the next frame.
            fft.columnsToRows(spec, fineColumns, y0, count, tile, rowFloats, true);
            for (int r = 0; r < count; r++) {
                int o = r * rowFloats, y = y0 + r;
                fft.realRowInverse(tile, o);
                if (rlOut != null) System.arraycopy(tile, o, w.full, y * w2, w2);
                else System.arraycopy(tile, o, out, y * ow, ow);
            }
        }
        if (rows < h2)
            for (int j = 0; j < fineColumns.length; j++) Arrays.fill(spec, j * fineColumnFloats + 2 * rows, j * fineColumnFloats + 2 * h2, 0f);
        if (rlOut == null) return;
        rlOut.deconvolveInPlace(w.full, rlSteps);
        for (int y = 0; y < oh; y++) System.arraycopy(w.full, y * w2, out, y * ow, ow);
    }
}
