package org.lagsim.estimate;

import org.lagsim.fourier.DoubleGridInverse;
import org.lagsim.fourier.Fft2D;
import org.lagsim.fourier.Spectra;
import org.lagsim.model.BandSeparation;
import org.lagsim.model.SimFrame;
import org.lagsim.optics.Optics;

import java.util.stream.IntStream;

/**
 * The spectra every estimation step works on: the background-subtracted, windowed raw planes of
 * the estimation field (a central crop of large frames, zero-padded to at least MIN_GRID bins), the
 * detection OTF on that grid, the mean (zero-order) spectrum of all planes, its whitened and
 * OTF-weighted versions on the 2x grid, and the noise power per bin.
 */
final class EstimationSpectra {
    /** Smallest transform size of the estimation (fields below are zero-padded to it). */
    static final int MIN_GRID = 256;

    final SimFrame frame;
    final Optics optics;
    final int x0, y0, cw, ch;  // crop in the raw frame
    final int n, m;            // raw transform size
    final int n2, m2;          // 2x transform size
    final int nA, nP;
    final float[][] spec;      // windowed raw spectra, n x m complex
    final float[] otf;         // detection OTF on the raw grid
    final float[] c0;          // mean spectrum of all planes
    final float[] a2;          // c0 * otf on the 2x grid, real image of 2n x 2m values (refinement; null when not asked for)
    final float[] a2w;         // whitened c0 on the 2x grid, real space, interleaved complex (coarse search; null when not asked for)
    final double noisePerBin;  // noise power per bin of one raw plane
    final double c0NoisePerBin; // noise power per bin of c0: includes the camera's fixed pattern, which averaging the planes does not reduce

    /** Spectra for both the coarse search and the refinement. */
    EstimationSpectra(SimFrame frame, Optics optics, double background, int maxFieldPx) {
        this(frame, optics, background, maxFieldPx, true, true);
    }

    /** @param search @param refine whether the coarse search's (a2w) and the refinement's (a2) 2x-grid zero order are made */
    EstimationSpectra(SimFrame frame, Optics optics, double background, int maxFieldPx, boolean search, boolean refine) {
        this.frame = frame;
        this.optics = optics;
        cw = Math.min(frame.width(), maxFieldPx);
        ch = Math.min(frame.height(), maxFieldPx);
        x0 = (frame.width() - cw) / 2;
        y0 = (frame.height() - ch) / 2;
        // Small fields are zero-padded (the window has already brought their borders to zero) to at
        // least MIN_GRID bins: a finer spectrum locates the peak better before the refinement.
        n = Fft2D.smoothSize(Math.max(cw, MIN_GRID));
        m = Fft2D.smoothSize(Math.max(ch, MIN_GRID));
        n2 = 2 * n;
        m2 = 2 * m;
        nA = frame.nAngles();
        nP = frame.nPhases();
        spec = transformPlanes(background);
        otf = new float[n * m];
        for (int v = 0; v < m; v++)
            for (int u = 0; u < n; u++) otf[v * n + u] = (float) optics.otf(Spectra.frequency(u, n), Spectra.frequency(v, m));
        c0 = new float[2 * n * m];
        for (float[] s : spec) for (int i = 0; i < c0.length; i++) c0[i] += s[i] / frame.nPlanes();
        noisePerBin = noiseFloor(spec);
        c0NoisePerBin = Math.max(noiseFloor(new float[][] {c0}), noisePerBin / frame.nPlanes());
        // Two transforms, not one for the pair (as real and imaginary part): the OTF-weighted zero
        // order is orders of magnitude larger than the whitened one, whose image would drown in
        // the other's rounding errors (and in its Nyquist bins, which are not Hermitian once padded).
        a2w = search ? DoubleGridInverse.inverse(whitened(c0, c0NoisePerBin), n, m) : null;
        a2 = refine ? realPart(DoubleGridInverse.inverse(otfWeighted(c0), n, m)) : null;
    }

    private static float[] realPart(float[] c) {
        float[] r = new float[c.length / 2];
        for (int i = 0; i < r.length; i++) r[i] = c[2 * i];
        return r;
    }

    /**
     * Background-subtracted, windowed (so the field's borders don't streak the spectrum) raw
     * spectra; two real planes per complex transform (as real and imaginary part).
     */
    private float[][] transformPlanes(double background) {
        float[] win = Spectra.edgeWindow(cw, ch);
        int planes = frame.nPlanes();
        float[][] out = new float[planes][];
        IntStream.range(0, (planes + 1) / 2).parallel().forEach(t -> {
            int i = 2 * t;
            float[] c = new float[2 * n * m];
            for (int part = 0; part < 2 && i + part < planes; part++) {
                float[] src = frame.plane(i + part);
                for (int y = 0; y < ch; y++)
                    for (int x = 0; x < cw; x++)
                        c[2 * (y * n + x) + part] = (float) ((src[(y + y0) * frame.width() + x + x0] - background) * win[y * cw + x]);
            }
            Fft2D.of(n, m).forward(c);
            if (i + 1 < planes) {
                float[][] two = Spectra.splitPair(c, n, m);
                out[i] = two[0];
                out[i + 1] = two[1];
            } else {
                out[i] = c;
            }
        });
        return out;
    }

    /** Mean power per bin of these spectra outside the OTF support, where only noise lives; 0 when there is no such region. */
    private double noiseFloor(float[][] spectra) {
        double fc = optics.cutoffCyclesPerPx();
        double s = 0;
        long cnt = 0;
        for (int v = 0; v < m; v++)
            for (int u = 0; u < n; u++) {
                double fx = Spectra.frequency(u, n), fy = Spectra.frequency(v, m);
                if (fx * fx + fy * fy < 1.21 * fc * fc) continue;
                for (float[] sp : spectra) {
                    int i = 2 * (v * n + u);
                    s += sp[i] * sp[i] + sp[i + 1] * sp[i + 1];
                }
                cnt += spectra.length;
            }
        return cnt < 64 ? 0 : s / cnt;
    }

    /**
     * The spectrum with unit magnitude where signal dominates, fading out where noise does, times
     * the OTF. Without this the object's mean and low frequencies dominate the correlation and pull
     * the peak towards small |k| whenever the pattern lies near or beyond the widefield cutoff.
     */
    float[] whitened(float[] s, double noisePower) {
        double eps = Math.sqrt(Math.max(noisePower, 1e-30)) * 2;
        float[] out = new float[s.length];
        for (int i = 0; i < n * m; i++) {
            double re = s[2 * i], im = s[2 * i + 1];
            double g = otf[i] / (Math.sqrt(re * re + im * im) + eps);
            out[2 * i] = (float) (re * g);
            out[2 * i + 1] = (float) (im * g);
        }
        return out;
    }

    float[] otfWeighted(float[] s) {
        float[] out = new float[s.length];
        for (int i = 0; i < n * m; i++) { out[2 * i] = s[2 * i] * otf[i]; out[2 * i + 1] = s[2 * i + 1] * otf[i]; }
        return out;
    }

    float[] toDoubleGrid(float[] rawSpec) { return DoubleGridInverse.inverse(rawSpec, n, m); }

    /** The +1 band of an angle separated with these phases (still carrying m/2 and the angle's brightness). */
    float[] plusBand(int angle, BandSeparation sep) {
        float[] b = new float[2 * n * m];
        for (int p = 0; p < nP; p++) {
            float[] s = spec[angle * nP + p];
            float cr = (float) sep.plusRe(p), ci = (float) sep.plusIm(p);
            for (int i = 0; i < n * m; i++) {
                float re = s[2 * i], im = s[2 * i + 1];
                b[2 * i] += cr * re - ci * im;
                b[2 * i + 1] += cr * im + ci * re;
            }
        }
        return b;
    }

    /** Noise power per bin of the +1 band separated with these weights. */
    double plusNoise(BandSeparation sep) {
        double noise = 0;
        for (int p = 0; p < nP; p++) noise += (sep.plusRe(p) * sep.plusRe(p) + sep.plusIm(p) * sep.plusIm(p)) * noisePerBin;
        return noise;
    }

    /**
     * Mean brightness of an angle's planes over the mean of all planes (the windowed images' sums,
     * the DC bins). The plan equalises angles to the mean before separating; the modulation is
     * measured against this angle's own zero order so unequal brightness does not bias it.
     */
    double relativeBrightness(int angle) {
        double all = 0, own = 0;
        for (int i = 0; i < spec.length; i++) all += spec[i][0] / spec.length;
        for (int p = 0; p < nP; p++) own += spec[angle * nP + p][0] / nP;
        return all > 0 && own > 0 ? own / all : 1;
    }

    /** Frequency (cycles per raw pixel) of 2x-grid bin index u along x. */
    double fx2(int u) { return Fft2D.signedIndex(u, n2) / (double) n; }

    double fy2(int v) { return Fft2D.signedIndex(v, m2) / (double) m; }
}
