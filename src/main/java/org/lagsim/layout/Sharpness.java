package org.lagsim.layout;

/**
 * Picks the most in-focus slice of a z-stack for pattern estimation (thesis 2.5.2): the slice whose
 * widefield image has the largest normalised gradient energy. Dividing by the squared mean keeps a
 * brighter but blurred slice from winning.
 */
public final class Sharpness {
    private Sharpness() {}

    /** Gradient energy of an image divided by its squared mean intensity. */
    public static double of(float[] image, int width, int height) {
        double grad = 0, sum = 0;
        for (int y = 0; y < height - 1; y++)
            for (int x = 0; x < width - 1; x++) {
                int i = y * width + x;
                double gx = image[i + 1] - image[i], gy = image[i + width] - image[i];
                grad += gx * gx + gy * gy;
                sum += image[i];
            }
        double mean = sum / ((double) (width - 1) * (height - 1));
        return mean == 0 ? 0 : grad / (mean * mean);
    }

    /** Index of the sharpest image. */
    public static int sharpest(float[][] images, int width, int height) {
        int best = 0;
        double bestV = Double.NEGATIVE_INFINITY;
        for (int i = 0; i < images.length; i++) {
            double v = of(images[i], width, height);
            if (v > bestV) { bestV = v; best = i; }
        }
        return best;
    }
}
