package org.lagsim.align;

import org.junit.jupiter.api.Test;

import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** Mismatched bead pairs are rejected, so they do not pull the fitted transform. */
class TransformFitTest {

    @Test
    void mismatchedPairsAreRejectedAndTheShiftIsKept() {
        for (long seed = 1; seed <= 4; seed++) {
            Random rnd = new Random(seed);
            int n = 33, bad = 3;
            double tx = 0.7, ty = -0.4, noise = 0.02;
            double[][] ref = new double[n][], ch = new double[n][];
            for (int i = 0; i < n; i++) {
                ref[i] = new double[] {10 + 180 * rnd.nextDouble(), 10 + 180 * rnd.nextDouble()};
                ch[i] = new double[] {ref[i][0] - tx + noise * rnd.nextGaussian(), ref[i][1] - ty + noise * rnd.nextGaussian()};
            }
            // Three pairs matched to the wrong bead: 2 px off, in random directions.
            for (int i = 0; i < bad; i++) {
                double a = 2 * Math.PI * rnd.nextDouble();
                ch[i][0] += 2 * Math.cos(a);
                ch[i][1] += 2 * Math.sin(a);
            }
            for (TransformModel m : new TransformModel[] {TransformModel.TRANSLATION, TransformModel.AFFINE, TransformModel.AUTO}) {
                TransformFit.Fit f = TransformFit.robust(ref, ch, m, new double[] {200, 200});
                for (int i = 0; i < bad; i++) assertFalse(f.kept[i], "seed " + seed + ", " + m + ": pair " + i + " is 2 px off");
                // A good pair lies beyond 3.5 sigma with probability 0.2 %, and the robust sigma of 30 pairs scatters: allow one.
                assertTrue(f.keptCount() >= n - bad - 1, "seed " + seed + ", " + m + ": kept " + f.keptCount() + " of " + (n - bad) + " good pairs");
                // With all pairs kept the shift would be pulled by about 3 x 2 px / 33 = 0.18 px.
                double[] at = {f.p[0] * 100 + f.p[1] * 100 + f.p[4] - 100, f.p[2] * 100 + f.p[3] * 100 + f.p[5] - 100};
                assertEquals(tx, at[0], 0.015, "seed " + seed + ", " + m);
                assertEquals(ty, at[1], 0.015, "seed " + seed + ", " + m);
                assertTrue(f.rms(ref, ch) < 0.04, "seed " + seed + ", " + m + ": rms " + f.rms(ref, ch));
            }
        }
    }
}
