package org.lagsim.simulate;

import org.apache.commons.math3.special.BesselJ;
import org.junit.jupiter.api.Test;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

class DefocusOtfTest {
    private static double ideal(double r) {
        return r >= 1 ? 0 : 2 / Math.PI * (Math.acos(r) - r * Math.sqrt(1 - r * r));
    }

    /**
     * Stokseth's approximation (J. Opt. Soc. Am. 59, 1969) of the defocused OTF, with s = 2 r in
     * 0..2 and w the defocus in waves at the pupil's edge: (1 - 0.69 s + 0.0076 s^2 + 0.043 s^3)
     * jinc(4 pi w s (1 - s/2)), jinc(x) = 2 J1(x) / x.
     */
    private static double stokseth(double r, double w) {
        double s = 2 * r;
        double poly = 1 - 0.69 * s + 0.0076 * s * s + 0.043 * s * s * s;
        double x = 4 * Math.PI * w * s * (1 - s / 2);
        double jinc = Math.abs(x) < 1e-9 ? 1 : 2 * BesselJ.value(1, x) / x;
        return poly * jinc;
    }

    @Test
    void inFocusItIsTheIdealCircularPupilOtf() {
        for (double[] lens : new double[][] {{1.2, 1.333, 600}, {1.49, 1.518, 525}, {0.5, 1.0, 500}}) {
            DefocusOtf d = new DefocusOtf(lens[0], lens[1], lens[2], 0);
            double worst = 0;
            for (double r = 0; r <= 1.0001; r += 0.01) worst = Math.max(worst, Math.abs(d.at(r) - ideal(r)));
            System.out.printf("in focus NA %.2f: largest difference from the formula %.5f%n", lens[0], worst);
            assertTrue(worst < 0.0002, "largest difference " + worst);
        }
    }

    @Test
    void paraxialDefocusAgreesWithStokseth() {
        // A low NA in air is paraxial: the defocus phase is quadratic in the pupil radius, as Stokseth assumes.
        double na = 0.25, n = 1.0, lambda = 500;
        for (double waves : new double[] {0.25, 0.5, 1, 2}) {
            double z = waves * lambda / (n - Math.sqrt(n * n - na * na));
            DefocusOtf d = new DefocusOtf(na, n, lambda, z);
            assertEquals(waves, d.edgeWaves(), 1e-9);
            double worst = 0;
            for (double r = 0; r < 1; r += 0.01) worst = Math.max(worst, Math.abs(d.at(r) - stokseth(r, waves)));
            System.out.printf("defocus %.2f waves: largest difference from Stokseth %.4f%n", waves, worst);
            assertTrue(worst < 0.04, "largest difference " + worst + " at " + waves + " waves");
        }
    }

    @Test
    void defocusLowersTheTransferAndTheSignDoesNotMatter() {
        double r = 0.67;
        double h0 = new DefocusOtf(1.2, 1.333, 600, 0).at(r);
        double prev = h0;
        for (double z : new double[] {100, 200, 300}) {
            double h = new DefocusOtf(1.2, 1.333, 600, z).at(r);
            assertTrue(h < prev, "transfer at the pattern frequency falls with defocus: " + h + " after " + prev);
            assertEquals(h, new DefocusOtf(1.2, 1.333, 600, -z).at(r), 1e-6);
            prev = h;
        }
        assertTrue(Math.abs(new DefocusOtf(1.2, 1.333, 600, 2000).at(r)) < 0.02 * h0, "2 um out of focus the fringes are gone");
    }

    @Test
    void refusesDefocusItCannotSample() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> new DefocusOtf(1.49, 1.518, 525, 20000));
        assertTrue(e.getMessage().contains("far-defocus"), e.getMessage());
    }
}
