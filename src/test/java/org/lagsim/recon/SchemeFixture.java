package org.lagsim.recon;

import org.lagsim.estimate.AngleParameters;
import org.lagsim.estimate.IlluminationParameters;
import org.lagsim.fourier.Fft2D;
import org.lagsim.optics.Optics;

import java.util.ArrayList;
import java.util.List;
import java.util.Random;

/**
 * A small, independent SIM forward model for the filter-scheme tests and the filter figure: an
 * in-focus layer of Gaussian beads and filaments under the 3 x 3 sinusoidal patterns, an optional
 * unmodulated out-of-focus layer (broad defocused blobs), both imaged on the 2x output grid with
 * the detection OTF (pupil times pixel integration) and sampled at every second pixel: the blurred
 * image is band-limited below the camera's Nyquist frequency, so the sampling is exact, and the
 * truth lives on the very grid the object was drawn on. Then a peak photon count, Poisson noise
 * and a camera offset. It keeps the layers apart so tests can
 * measure how much of each survives a reconstruction.
 */
final class SchemeFixture {
    static final double OFFSET = 100;

    final int size;
    final Optics optics;
    final IlluminationParameters params;
    final double modulation;
    private final Random rnd;
    private final double[][] spots = new double[4][]; // x, y (raw px), sigma (raw px), weight
    private int nSpots;

    /** 60X water lens at 561 nm (cutoff 0.432 cycles/px), optical-sectioning pattern at 0.67x of the cutoff. */
    static SchemeFixture water60x(int size, long seed) {
        return new SchemeFixture(size, new Optics(1.2, 600, 108), 0.67, 0.8, seed);
    }

    SchemeFixture(int size, Optics optics, double kFraction, double modulation, long seed) {
        this.size = size;
        this.optics = optics;
        this.modulation = modulation;
        this.rnd = new Random(seed);
        double k = kFraction * optics.cutoffCyclesPerPx();
        List<AngleParameters> angles = new ArrayList<>();
        for (int a = 0; a < 3; a++) {
            double dir = Math.toRadians(17 + 60 * a);
            angles.add(new AngleParameters(k * Math.cos(dir), k * Math.sin(dir), AngleParameters.equidistantPhases(0.3 + 1.1 * a, 3), modulation));
        }
        params = new IlluminationParameters(angles);
        for (int i = 0; i < 4; i++) spots[i] = new double[64];
    }

    double kMagnitude() { return params.angle(0).kMagnitude(); }

    /** Point-like beads (40 nm FWHM) of random brightness, at least 3 px from the edges. */
    SchemeFixture beads(int count) {
        double sg = 40 / optics.pixelNm() / 2.355;
        for (int i = 0; i < count; i++)
            add(3 + rnd.nextDouble() * (size - 6), 3 + rnd.nextDouble() * (size - 6), sg, 0.5 + rnd.nextDouble());
        return this;
    }

    /** Smoothly curving filaments (30 nm FWHM), as chains of spots 10 nm apart. */
    SchemeFixture filaments(int count) {
        double sg = 30 / optics.pixelNm() / 2.355, step = 10 / optics.pixelNm();
        for (int f = 0; f < count; f++) {
            double x = rnd.nextDouble() * size, y = rnd.nextDouble() * size, dir = rnd.nextDouble() * 2 * Math.PI;
            for (int i = 0; i < 600; i++) {
                if (x > 2 && y > 2 && x < size - 2 && y < size - 2) add(x, y, sg, 0.04);
                dir += 0.03 * rnd.nextGaussian();
                x += step * Math.cos(dir);
                y += step * Math.sin(dir);
            }
        }
        return this;
    }

    private void add(double x, double y, double sg, double w) {
        if (nSpots == spots[0].length) for (int i = 0; i < 4; i++) spots[i] = java.util.Arrays.copyOf(spots[i], 2 * nSpots);
        spots[0][nSpots] = x;
        spots[1][nSpots] = y;
        spots[2][nSpots] = sg;
        spots[3][nSpots] = w;
        nSpots++;
    }

    /** The in-focus object sampled on a grid of the given spacing (raw px) with pixel (i, j) at (j s + origin, i s + origin). */
    float[] object(int n, double spacing, double origin) {
        float[] out = new float[n * n];
        for (int p = 0; p < nSpots; p++) {
            double sx = spots[0][p], sy = spots[1][p], sg = Math.max(spots[2][p], 0.3 * spacing), w = spots[3][p];
            double reach = 4 * sg;
            int j0 = Math.max(0, (int) Math.floor((sx - reach - origin) / spacing)), j1 = Math.min(n - 1, (int) Math.ceil((sx + reach - origin) / spacing));
            int i0 = Math.max(0, (int) Math.floor((sy - reach - origin) / spacing)), i1 = Math.min(n - 1, (int) Math.ceil((sy + reach - origin) / spacing));
            double norm = w / (2 * Math.PI * sg * sg);
            for (int i = i0; i <= i1; i++)
                for (int j = j0; j <= j1; j++) {
                    double dx = j * spacing + origin - sx, dy = i * spacing + origin - sy;
                    out[i * n + j] += (float) (norm * Math.exp(-(dx * dx + dy * dy) / (2 * sg * sg)));
                }
        }
        return out;
    }

    /** The out-of-focus layer on the fine grid, before scaling: broad blobs, low-passed by a 2 um defocus blur. */
    private float[] layerFine(long seed) {
        int n = 2 * size;
        Random r = new Random(seed);
        float[] out = new float[n * n];
        double blobSigma = 1500 / optics.pixelNm() * 2; // in fine px
        for (int b = 0; b < 12; b++) {
            double cx = r.nextDouble() * n, cy = r.nextDouble() * n, w = 0.5 + r.nextDouble();
            for (int i = 0; i < n; i++)
                for (int j = 0; j < n; j++) {
                    // Periodic distance, so the layer has no edge the FFT would see as a jump.
                    double dx = Math.min(Math.abs(j - cx), n - Math.abs(j - cx)), dy = Math.min(Math.abs(i - cy), n - Math.abs(i - cy));
                    out[i * n + j] += (float) (w * Math.exp(-(dx * dx + dy * dy) / (2 * blobSigma * blobSigma)));
                }
        }
        return out;
    }

    /** One acquisition and its layers; widefield images are the mean of the 9 planes, in photons per raw pixel. */
    static final class Acquisition {
        SimFrame frame;           // with noise (unless noise-free) and offset
        SimFrame inFocusOnly;     // noise-free, in-focus layer only, with offset
        SimFrame outOfFocusOnly;  // noise-free, out-of-focus layer only, with offset
        float[] widefieldInFocus; // noise-free widefield of the in-focus layer
        float[] widefieldLayer;   // noise-free widefield of the out-of-focus layer
        float[] truth;            // band-limited in-focus truth on the 2x grid, same units as the upsampled widefield
        float[] layerTruth;       // the out-of-focus layer on the 2x grid, same units
    }

    /**
     * @param peakPhotons photons in the brightest in-focus raw pixel (widefield-equivalent)
     * @param layerRatio mean out-of-focus signal over mean in-focus signal (0 for none)
     * @param noise Poisson noise on or off
     */
    Acquisition acquire(double peakPhotons, double layerRatio, boolean noise, long seed) {
        int n = 2 * size;
        // Fine pixel (i, j) at raw (j/2, i/2): raw pixel (i, j) is fine pixel (2i, 2j).
        float[] obj = object(n, 0.5, 0);
        float[] layer = layerRatio > 0 ? layerFine(seed + 1) : null;
        float[] otf = new float[n * n];
        for (int v = 0; v < n; v++)
            for (int u = 0; u < n; u++) {
                double fx = 2.0 * Fft2D.signedIndex(u, n) / n, fy = 2.0 * Fft2D.signedIndex(v, n) / n; // raw cycles/px
                otf[v * n + u] = (float) optics.otf(fx, fy);
            }
        float[][] inFocus = new float[9][];
        for (int a = 0; a < 3; a++) {
            AngleParameters ap = params.angle(a);
            for (int p = 0; p < 3; p++) {
                float[] lit = new float[n * n];
                for (int i = 0; i < n; i++)
                    for (int j = 0; j < n; j++) {
                        double x = j / 2.0, y = i / 2.0;
                        lit[i * n + j] = (float) (obj[i * n + j] * (1 + modulation * Math.cos(2 * Math.PI * (ap.kx() * x + ap.ky() * y) + ap.phase(p))));
                    }
                inFocus[a * 3 + p] = sample(FilterFixtures.convolve(lit, otf, n, n), n);
            }
        }
        float[] wfIn = new float[size * size];
        for (float[] pl : inFocus) for (int i = 0; i < wfIn.length; i++) wfIn[i] += pl[i] / 9;
        double peak = 0, meanIn = 0;
        for (float v : wfIn) { peak = Math.max(peak, v); meanIn += v / wfIn.length; }
        double scale = peakPhotons / peak;
        float[] wfLayer = new float[size * size];
        if (layer != null) {
            float[] l = sample(FilterFixtures.convolve(layer, otf, n, n), n);
            double meanL = 0;
            for (float v : l) meanL += v / l.length;
            double ls = layerRatio * meanIn / meanL;
            for (int i = 0; i < l.length; i++) wfLayer[i] = (float) (l[i] * ls);
        }
        Acquisition acq = new Acquisition();
        float[][] noisy = new float[9][], clean = new float[9][], layerOnly = new float[9][];
        Random r = new Random(seed);
        for (int k = 0; k < 9; k++) {
            float[] mean = new float[size * size];
            clean[k] = new float[size * size];
            layerOnly[k] = new float[size * size];
            for (int i = 0; i < mean.length; i++) {
                float in = (float) (inFocus[k][i] * scale);
                mean[i] = Math.max(0, in + (float) (wfLayer[i] * scale));
                clean[k][i] = in + (float) OFFSET;
                layerOnly[k][i] = (float) (wfLayer[i] * scale + OFFSET);
            }
            float[] counts = noise ? FilterFixtures.poisson(mean, r.nextLong()) : mean;
            for (int i = 0; i < counts.length; i++) counts[i] += (float) OFFSET;
            noisy[k] = counts;
        }
        for (int i = 0; i < wfIn.length; i++) { wfIn[i] *= (float) scale; wfLayer[i] *= (float) scale; }
        acq.frame = SimFrame.of(size, size, noisy);
        acq.inFocusOnly = SimFrame.of(size, size, clean);
        acq.outOfFocusOnly = SimFrame.of(size, size, layerOnly);
        acq.widefieldInFocus = wfIn;
        acq.widefieldLayer = wfLayer;
        float[] wfUp = upsample(wfIn, size), t = bandLimitedTruth();
        double ts = FilterFixtures.sum(wfUp) / FilterFixtures.sum(t);
        for (int i = 0; i < t.length; i++) t[i] *= (float) ts;
        acq.truth = t;
        acq.layerTruth = upsample(wfLayer, size);
        return acq;
    }

    private float[] sample(float[] fine, int n) {
        float[] out = new float[size * size];
        for (int i = 0; i < size; i++)
            for (int j = 0; j < size; j++) out[i * size + j] = fine[2 * i * n + 2 * j];
        return out;
    }

    /**
     * The in-focus object as an ideal SIM microscope would show it on the 2x output grid (pixel
     * (i, j) at raw (j/2, i/2)): filtered by the widefield OTF shape stretched to the SIM support
     * cutoff + |k|. That transfer function is non-negative with a non-negative PSF, so the truth
     * has no negative lobes that a non-negative reconstruction could never match.
     */
    float[] bandLimitedTruth() {
        int n = 2 * size;
        float[] obj = object(n, 0.5, 0);
        double support = optics.cutoffCyclesPerPx() + kMagnitude();
        float[] otf = new float[n * n];
        for (int v = 0; v < n; v++)
            for (int u = 0; u < n; u++) {
                double fx = 2.0 * Fft2D.signedIndex(u, n) / n, fy = 2.0 * Fft2D.signedIndex(v, n) / n;
                otf[v * n + u] = (float) optics.radialOtf(Math.hypot(fx, fy) / support);
            }
        return FilterFixtures.convolve(obj, otf, n, n);
    }

    /** A raw-grid image brought to the 2x output grid by Fourier interpolation, for like-for-like comparisons. */
    static float[] upsample(float[] img, int size) {
        float[] c = Fft2D.toComplex(img);
        Fft2D.of(size, size).forward(c);
        float[] big = org.lagsim.fourier.Spectra.zeroPadToDouble(c, size, size);
        Fft2D.of(2 * size, 2 * size).inverse(big);
        float[] out = new float[4 * size * size];
        for (int i = 0; i < out.length; i++) out[i] = 4 * big[2 * i];
        return out;
    }
}
