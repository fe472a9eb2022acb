package org.lagsim.simulate;

import org.lagsim.model.IlluminationParameters;
import org.lagsim.model.SimFrame;
import org.lagsim.optics.Optics;

import java.util.List;

/**
 * A simulated raw SIM acquisition with its ground truth: raw planes in ADU (raw order, phases
 * fastest, then angles, then frames), the true illumination parameters and optics, the in-focus
 * object of every frame and the out-of-focus layer on the 2x output grid (pixel (i, j) centred at
 * raw coordinate (j/2, i/2)), and noise-free raw-grid images for error measurements. Truth images
 * are in photons per raw pixel area, on the same scale as the raw planes minus the camera offset
 * divided by the gain.
 */
public final class SimulatedStack {
    private final SimulationSettings settings;
    private final float[][] raw;
    private final IlluminationParameters params;
    private final List<float[]> truths;
    private final float[] outOfFocus2x;
    private final float[] outOfFocusRaw;
    private final float[] inFocusWidefieldRaw;
    private final float[][] outOfFocusPlanes;

    SimulatedStack(SimulationSettings settings, float[][] raw, IlluminationParameters params, List<float[]> truths,
                   float[] outOfFocus2x, float[] outOfFocusRaw, float[] inFocusWidefieldRaw, float[][] outOfFocusPlanes) {
        this.outOfFocusPlanes = outOfFocusPlanes;
        this.settings = settings;
        this.raw = raw;
        this.params = params;
        this.truths = truths;
        this.outOfFocus2x = outOfFocus2x;
        this.outOfFocusRaw = outOfFocusRaw;
        this.inFocusWidefieldRaw = inFocusWidefieldRaw;
    }

    public SimulationSettings settings() { return settings; }
    public int width() { return settings.width(); }
    public int height() { return settings.height(); }
    public int nFrames() { return settings.frames(); }
    public int nAngles() { return settings.nAngles(); }
    public int planesPerFrame() { return 3 * settings.nAngles(); }
    public Optics optics() { return settings.optics(); }
    public IlluminationParameters parameters() { return params; }
    /** Camera offset in ADU, the background a reconstruction should subtract. */
    public double cameraOffset() { return settings.offset(); }

    /** All raw planes in raw order; the arrays are shared, not copied. */
    public float[][] rawPlanes() { return raw; }

    /** The raw planes of time frame t (0-based); the arrays are shared. */
    public float[][] framePlanes(int t) {
        checkFrame(t);
        int n = planesPerFrame();
        float[][] p = new float[n][];
        System.arraycopy(raw, t * n, p, 0, n);
        return p;
    }

    /** Time frame t (0-based) as a SIM frame; needs a field of at least 64 px. */
    public SimFrame frame(int t) {
        return SimFrame.of(width(), height(), nAngles(), 3, framePlanes(t));
    }

    /** In-focus object of frame t on the 2x grid (2 width x 2 height), photons per raw pixel area. */
    public float[] truth(int t) {
        checkFrame(t);
        return truths.get(Math.min(t, truths.size() - 1)).clone();
    }

    /** The defocused out-of-focus layer on the 2x grid, photons per raw pixel area (zeros when disabled). */
    public float[] outOfFocus2x() { return outOfFocus2x.clone(); }

    /**
     * What the out-of-focus light adds to a raw plane on average (photons, noise-free): the far-defocus
     * layer plus every defocused layer under uniform illumination (their mean over the phases).
     */
    public float[] outOfFocusRaw() { return outOfFocusRaw.clone(); }

    /**
     * What the out-of-focus light adds to plane p of a frame (0..planesPerFrame-1, photons, noise-free,
     * before angle brightness and bleaching): the far-defocus layer plus the defocused layers' own
     * attenuated fringes.
     */
    public float[] outOfFocusPlane(int p) {
        if (p < 0 || p >= planesPerFrame()) throw new IllegalArgumentException("plane " + p + " is outside 0.." + (planesPerFrame() - 1));
        return outOfFocusPlanes[p].clone();
    }

    /**
     * The simulated out-of-focus fraction: the share of the detected light that the pattern does not
     * modulate as it modulates in-focus light, (sum over layers of s_L (1 - rho_L)) / (1 + sum of s_L), where
     * s_L is a layer's strength (its light as a multiple of the in-focus light, the far-defocus layer
     * included) and rho_L = H_z(|k|) / H_0(|k|) is its fringe contrast relative to in-focus light (the
     * defocused OTF over the in-focus OTF at the pattern frequency, mean over the angles; 0 for the
     * far-defocus layer and whenever the pattern is beyond the cutoff).
     */
    public double outOfFocusFraction() {
        SimulationSettings s = settings;
        double total = s.totalOutOfFocusStrength();
        if (total == 0) return 0;
        double unmodulated = s.outOfFocusFraction();
        double cutoff = s.optics().cutoffCyclesPerPx();
        for (int i = 0; i < s.layerCount(); i++) {
            DefocusOtf d = new DefocusOtf(s.na(), s.immersionIndex(), s.emissionNm(), 1000 * s.layerDefocusUm(i));
            double rho = 0;
            for (int a = 0; a < params.nAngles(); a++) {
                double r = params.angle(a).kMagnitude() / cutoff;
                double h0 = r >= 1 ? 0 : 2 / Math.PI * (Math.acos(r) - r * Math.sqrt(1 - r * r));
                rho += h0 > 1e-3 ? d.at(r) / h0 / params.nAngles() : 0;
            }
            unmodulated += s.layerStrength(i) * (1 - rho);
        }
        return unmodulated / (1 + total);
    }

    /**
     * Noise-free raw-grid image of frame 0's in-focus object under uniform illumination (photons):
     * the mean over the phases of one angle without noise and out-of-focus light.
     */
    public float[] inFocusWidefieldRaw() { return inFocusWidefieldRaw.clone(); }

    private void checkFrame(int t) {
        if (t < 0 || t >= nFrames()) throw new IllegalArgumentException("frame " + t + " is outside 0.." + (nFrames() - 1));
    }
}
