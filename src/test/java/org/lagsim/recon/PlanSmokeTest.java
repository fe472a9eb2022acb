package org.lagsim.recon;

import org.junit.jupiter.api.Test;
import org.lagsim.optics.Optics;

import static org.junit.jupiter.api.Assertions.*;

class PlanSmokeTest {
    @Test
    void reconstructionIsSharperThanWidefield() {
        Optics o = new Optics(1.49, 525, 65);
        QuickFixture f = new QuickFixture(128, 128, o, 0.9, 0.8, 1, 0);
        long t0 = System.nanoTime();
        ReconstructionPlan plan = ReconstructionPlan.create(128, 128, o, f.params, FilterSettings.DEFAULT);
        long t1 = System.nanoTime();
        float[] out = plan.reconstruct(f.frame(), 0);
        long t2 = System.nanoTime();
        System.out.printf("plan %.1f ms, recon %.1f ms%n", (t1 - t0) / 1e6, (t2 - t1) / 1e6);
        // correlation with the point object on the 2x grid
        double cs = corr(out, f.object2x);
        float[] wf = Widefield.sum(f.frame());
        float[] wf2 = new float[4 * 128 * 128];
        for (int y = 0; y < 256; y++) for (int x = 0; x < 256; x++) wf2[y * 256 + x] = wf[(y / 2) * 128 + x / 2];
        double cw = corr(wf2, f.object2x);
        System.out.printf("corr sim %.3f widefield %.3f%n", cs, cw);
        assertTrue(cs > cw);
        // error vs apodised truth in the interior
        float[] truth = apodised(f.object2x, 256, 256, o, FilterSettings.DEFAULT);
        System.out.printf("rel err sim %.3f wf %.3f%n", relErr(out, truth, 256, 24), relErr(wf2, truth, 256, 24));
    }

    static float[] apodised(float[] obj, int W, int H, Optics o, FilterSettings fs) {
        float[] c = org.lagsim.fourier.Fft2D.toComplex(obj);
        org.lagsim.fourier.Fft2D fft = org.lagsim.fourier.Fft2D.of(W, H);
        fft.forward(c);
        double fc = o.cutoffCyclesPerPx();
        for (int v = 0; v < H; v++) for (int u = 0; u < W; u++) {
            double gx = org.lagsim.fourier.Fft2D.signedIndex(u, W) / (W / 2.0), gy = org.lagsim.fourier.Fft2D.signedIndex(v, H) / (H / 2.0);
            double r = Math.hypot(gx, gy) / (fs.apoCutoff() * fc);
            double a = r >= 1 ? 0 : Math.pow(1 - r, Math.sqrt(2) * fs.apoStrength());
            c[2 * (v * W + u)] *= a; c[2 * (v * W + u) + 1] *= a;
        }
        fft.inverse(c);
        float[] r = new float[W * H];
        for (int i = 0; i < r.length; i++) r[i] = c[2 * i];
        return r;
    }

    /** RMS error after best affine fit, relative to the RMS of the truth, over the interior. */
    static double relErr(float[] img, float[] truth, int W, int margin) {
        double sx = 0, sy = 0, sxx = 0, sxy = 0, n = 0;
        for (int y = margin; y < W - margin; y++) for (int x = margin; x < W - margin; x++) {
            double a = img[y * W + x], b = truth[y * W + x];
            sx += a; sy += b; sxx += a * a; sxy += a * b; n++;
        }
        double slope = (sxy - sx * sy / n) / (sxx - sx * sx / n), icp = (sy - slope * sx) / n;
        double e = 0, t = 0, mt = sy / n;
        for (int y = margin; y < W - margin; y++) for (int x = margin; x < W - margin; x++) {
            double a = img[y * W + x] * slope + icp, b = truth[y * W + x];
            e += (a - b) * (a - b); t += (b - mt) * (b - mt);
        }
        return Math.sqrt(e / t);
    }

    static double corr(float[] a, float[] b) {
        double ma = 0, mb = 0;
        for (int i = 0; i < a.length; i++) { ma += a[i]; mb += b[i]; }
        ma /= a.length; mb /= b.length;
        double sab = 0, saa = 0, sbb = 0;
        for (int i = 0; i < a.length; i++) { sab += (a[i] - ma) * (b[i] - mb); saa += (a[i] - ma) * (a[i] - ma); sbb += (b[i] - mb) * (b[i] - mb); }
        return sab / Math.sqrt(saa * sbb);
    }
}
