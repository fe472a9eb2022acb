package org.lagsim.recon;

import org.lagsim.fourier.Fft2D;

/**
 * Richardson-Lucy deconvolution, e &lt;- e * H^T conv (d / (H conv e)), with a real, non-negative,
 * symmetric transfer function given on the FFT grid of the image (FFT order, otf[0] = 1), in
 * float, with a positivity floor on data and estimate. Because the OTF is real and symmetric,
 * H^T = H and every convolution of a real image stays real; for even widths the real image is
 * transformed as a complex image of half the width (adjacent pixels as real and imaginary part),
 * so each convolution costs one half-size forward and one half-size inverse FFT and no copies.
 * One instance may deconvolve from several threads at once.
 */
public final class RichardsonLucy {
    /**
     * Floor for data and estimate, relative to the mean of the data: small enough not to bias
     * the bright structures, large enough that d / (H conv e) never divides by zero or flips sign.
     */
    static final float FLOOR_RELATIVE_TO_MEAN = 1e-4f;

    private final int width;
    private final int height;
    /** Even width: per bin (u, v) of the half-width grid, Z' = alpha Z(u, v) + i beta conj(Z(-u, -v)). */
    private final float[] alpha;
    private final float[] beta;
    /** Odd width: the OTF itself, applied on a full complex transform. */
    private final float[] fullOtf;

    /**
     * @param width image width, also the FFT width of the OTF grid
     * @param height image height
     * @param otf real transfer function of length width * height in FFT order, otf[0] = 1,
     *     non-negative and symmetric (otf(-u, -v) = otf(u, v))
     */
    public RichardsonLucy(int width, int height, float[] otf) {
        if (width < 2 || height < 2)
            throw new IllegalArgumentException("RL needs an image of at least 2x2 px, got " + width + "x" + height);
        if (otf == null || otf.length != width * height)
            throw new IllegalArgumentException("OTF has " + (otf == null ? 0 : otf.length) + " values; a " + width + "x" + height
                    + " image needs one per FFT bin (" + width * height + "): build it on the image's own FFT grid");
        if (Math.abs(otf[0] - 1) > 1e-3)
            throw new IllegalArgumentException("OTF at zero frequency is " + otf[0] + ", expected 1: normalise the OTF so RL preserves the total flux");
        for (float v : otf)
            if (!(v >= 0) || Float.isInfinite(v))
                throw new IllegalArgumentException("OTF value " + v + " is negative or not finite: RL needs a real non-negative OTF (use its magnitude)");
        this.width = width;
        this.height = height;
        if ((width & 1) == 0) {
            int hw = width / 2;
            alpha = new float[hw * height];
            beta = new float[hw * height];
            for (int v = 0; v < height; v++) {
                for (int u = 0; u < hw; u++) {
                    // Spectrum A of the real image from the half-width transform Z (even columns E,
                    // odd columns O): A(u) = E(u) + c O(u), A(u + w/2) = E(u) - c O(u), c = exp(-2 pi i u / w).
                    // Filtering A by H and going back to Z gives the alpha/beta form below.
                    double h1 = otf[v * width + u];
                    double h2 = otf[v * width + u + hw];
                    double p = (h1 + h2) / 2, m = (h1 - h2) / 2;
                    double theta = 2 * Math.PI * u / width;
                    alpha[v * hw + u] = (float) (p - m * Math.sin(theta));
                    beta[v * hw + u] = (float) (m * Math.cos(theta));
                }
            }
            fullOtf = null;
        } else {
            alpha = null;
            beta = null;
            fullOtf = otf.clone();
        }
    }

    /**
     * The transfer function that n RL steps give a weak-contrast image blurred by an OTF value h:
     * linearising the update around a smooth estimate gives e_n = (1 - h^2)^n e_0 + h d (1 - (1 - h^2)^n) / h^2
     * in Fourier space, so starting from the data (e_0 = d = h s) the object s is seen through
     * h (1 - h^2)^n + 1 - (1 - h^2)^n: h itself for n = 0, 1 where h = 1, and h + n h^2 for small h.
     * A Wiener stage after RL in must weight the bands with this, not with h, or it deconvolves twice.
     */
    public static double linearTransfer(double h, int steps) {
        if (h <= 0) return 0;
        double q = Math.pow(1 - h * h, steps);
        return h * q + 1 - q;
    }

    public int width() { return width; }
    public int height() { return height; }

    /**
     * Returns a new deconvolved image after the given number of steps, starting from the floored
     * data. Negative data (noise after background subtraction) is raised to the floor first, since
     * RL models non-negative Poisson counts. Thread-safe.
     */
    public float[] deconvolve(float[] image, int steps) {
        int n = width * height;
        if (image == null || image.length != n)
            throw new IllegalArgumentException("image has " + (image == null ? 0 : image.length) + " pixels, this RL was built for "
                    + width + "x" + height + " = " + n);
        if (steps < 0) throw new IllegalArgumentException("RL steps " + steps + " is negative: use 1 or more (5 is a good start)");
        double sum = 0;
        for (float v : image) {
            if (Float.isNaN(v) || Float.isInfinite(v))
                throw new IllegalArgumentException("image contains NaN or infinite values: replace them before deconvolving");
            sum += v;
        }
        float floor = (float) Math.max(Math.abs(sum) / n * FLOOR_RELATIVE_TO_MEAN, Float.MIN_NORMAL);
        float[] data = new float[n];
        for (int i = 0; i < n; i++) data[i] = Math.max(image[i], floor);
        float[] estimate = data.clone();
        float[] work = new float[fullOtf == null ? n : 2 * n];
        for (int s = 0; s < steps; s++) {
            if (fullOtf == null) {
                System.arraycopy(estimate, 0, work, 0, n);
                convolveEven(work);
                for (int i = 0; i < n; i++) work[i] = data[i] / Math.max(work[i], floor);
                convolveEven(work);
                for (int i = 0; i < n; i++) estimate[i] = Math.max(estimate[i] * work[i], floor);
            } else {
                for (int i = 0; i < n; i++) { work[2 * i] = estimate[i]; work[2 * i + 1] = 0; }
                convolveOdd(work);
                for (int i = 0; i < n; i++) { work[2 * i] = data[i] / Math.max(work[2 * i], floor); work[2 * i + 1] = 0; }
                convolveOdd(work);
                for (int i = 0; i < n; i++) estimate[i] = Math.max(estimate[i] * work[2 * i], floor);
            }
        }
        return estimate;
    }

    /** In place: a real image of even width, read as an interleaved complex image of half the width. */
    private void convolveEven(float[] img) {
        int hw = width / 2;
        Fft2D fft = Fft2D.of(hw, height);
        fft.forward(img);
        for (int v = 0; v < height; v++) {
            int pv = v == 0 ? 0 : height - v;
            for (int u = 0; u < hw; u++) {
                int pu = u == 0 ? 0 : hw - u;
                int b = v * hw + u, pb = pv * hw + pu;
                // Each bin's new value needs its partner's old value: update both at once, once.
                if (pb < b) continue;
                float a1 = img[2 * b], b1 = img[2 * b + 1];
                float al1 = alpha[b], be1 = beta[b];
                if (pb == b) {
                    img[2 * b] = al1 * a1 + be1 * b1;
                    img[2 * b + 1] = al1 * b1 + be1 * a1;
                } else {
                    float a2 = img[2 * pb], b2 = img[2 * pb + 1];
                    float al2 = alpha[pb], be2 = beta[pb];
                    img[2 * b] = al1 * a1 + be1 * b2;
                    img[2 * b + 1] = al1 * b1 + be1 * a2;
                    img[2 * pb] = al2 * a2 + be2 * b1;
                    img[2 * pb + 1] = al2 * b2 + be2 * a1;
                }
            }
        }
        fft.inverse(img);
    }

    /** In place on an interleaved complex array: plain multiplication by the OTF. */
    private void convolveOdd(float[] c) {
        Fft2D fft = Fft2D.of(width, height);
        fft.forward(c);
        for (int i = 0; i < fullOtf.length; i++) {
            c[2 * i] *= fullOtf[i];
            c[2 * i + 1] *= fullOtf[i];
        }
        fft.inverse(c);
    }
}
