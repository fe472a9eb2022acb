package org.lagsim.recon;

import org.lagsim.estimate.IlluminationParameters;
import org.lagsim.optics.Optics;

/** Public face of the quick fixture for tests in other packages. */
public final class QuickFixtureAccess {
    private final QuickFixture f;
    public QuickFixtureAccess(int size, Optics o, double kf, double m, long seed, double photons) { f = new QuickFixture(size, size, o, kf, m, seed, photons); }
    public SimFrame frame() { return f.frame(); }
    public IlluminationParameters params() { return f.params; }
}
