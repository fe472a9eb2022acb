package org.lagsim.estimate;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.lagsim.optics.Optics;
import org.lagsim.recon.QuickFixtureAccess;

class EstimatorSmokeTest {
    @ParameterizedTest
    @CsvSource({"1.49,525,65,1.04,256,0", "1.2,600,108,0.67,256,0", "1.2,600,108,0.67,256,20000", "1.49,525,65,1.04,256,100", "1.49,525,65,0.5,512,2000", "1.49,525,65,0.5,512,2000"})
    void recoversParameters(double na, double em, double px, double kf, int size, double photons) {
        Optics o = new Optics(na, em, px);
        QuickFixtureAccess f = new QuickFixtureAccess(size, o, kf, 0.8, 7, photons);
        long t0 = System.nanoTime();
        EstimationResult r = IlluminationEstimator.estimateDetailed(f.frame(), o, 0, EstimationSettings.DEFAULT);
        long t1 = System.nanoTime();
        System.out.printf("%n%s size %d kf %.2f photons %.0f: %.0f ms%n", o, size, kf, photons, (t1 - t0) / 1e6);
        for (int a = 0; a < 3; a++) {
            AngleParameters t = f.params().angle(a), e = r.parameters().angle(a);
            double s = Math.signum(t.kx() * e.kx() + t.ky() * e.ky());
            double dk = Math.hypot(t.kx() - s * e.kx(), t.ky() - s * e.ky()) * size;
            double[] pe = e.phases();
            StringBuilder sb = new StringBuilder();
            for (int p = 0; p < 3; p++) sb.append(String.format(" %.3f", IlluminationEstimator.wrap(s * pe[p] - t.phase(p))));
            System.out.printf("angle %d: dk %.4f bins, phase err%s, m %.3f (true %.2f), contrast %.1f%n", a, dk, sb, e.modulation(), t.modulation(), r.peakContrast(a));
        }
        r.notes().forEach(System.out::println);
    }
}
