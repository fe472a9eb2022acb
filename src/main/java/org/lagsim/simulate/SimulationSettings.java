package org.lagsim.simulate;

import org.lagsim.optics.Optics;

import java.util.Arrays;
import java.util.Locale;

/**
 * Everything the simulator needs to make a raw 2-beam SIM acquisition: field size, optics, pattern
 * (frequency, directions, phases, modulation), camera (peak photons, read noise, offset, gain),
 * sample (beads, filaments, both, or a line-pair test target), an optional out-of-focus layer, the
 * time series and the random seed. The instrument's imperfections can be added: unequal angle
 * brightness, |k| differing between angles, uneven phase steps, camera fixed-pattern noise, and no
 * pattern at all (widefield planes, to test that estimation refuses them). Immutable; build with {@link #builder()} or start from a named preset ({@link #preset}).
 * Lengths in nm, pattern frequency in cycles per raw pixel, angles in degrees.
 */
public final class SimulationSettings {
    /** The kind of in-focus object. */
    public enum Sample {
        BEADS, FILAMENTS, MIXED,
        /** Groups of parallel lines at spacings of 120-500 nm, along x and y: a resolution target with a strongly periodic spectrum. */
        LINE_PAIRS;

        public static Sample parse(String s) {
            for (Sample v : values()) if (v.name().replace("_", "-").equalsIgnoreCase(s.trim().replace("_", "-"))) return v;
            throw new IllegalArgumentException("unknown sample type '" + s + "': use beads, filaments, mixed or line-pairs");
        }
    }

    /** Names accepted by {@link #preset(String)}. */
    public static final String[] PRESETS = {"tirf100x", "water60x", "nyquist"};

    private final int width;
    private final int height;
    private final double na;
    private final double emissionNm;
    private final double pixelNm;
    private final double kCyclesPerPx;
    private final double[] directionsDeg;
    private final double directionJitterDeg;
    private final double[][] phases;
    private final double phaseStepErrorRad;
    private final double[] modulation;

    private final double[] kFactors;
    private final boolean patterned;
    private final double fixedPatternAdu;
    private final double columnPatternAdu;
    private final double peakPhotons;
    private final double readNoise;
    private final double offset;
    private final double gain;
    private final double outOfFocusFraction;
    private final double outOfFocusBlurNm;
    private final double[] layerStrength;
    private final double[] layerDefocusUm;
    private final double immersionIndex;
    private final Sample sample;
    private final double beadDensity;
    private final double filamentDensity;
    private final int frames;
    private final double driftNmPerFrame;
    private final double bleachPerFrame;
    private final double bleachPerPlane;
    private final double driftNmPerPlane;
    private final double[] angleBrightness;
    private final long seed;
    private final Long objectSeed;
    private final double[] objectView;

    private SimulationSettings(Builder b) {
        width = b.width;
        height = b.height;
        na = b.na;
        emissionNm = b.emissionNm;
        pixelNm = b.pixelNm;
        kCyclesPerPx = Double.isNaN(b.kCyclesPerPx) ? b.kFractionOfCutoff * 2 * b.na * b.pixelNm / b.emissionNm : b.kCyclesPerPx;
        directionsDeg = b.directionsDeg.clone();
        directionJitterDeg = b.directionJitterDeg;
        phases = b.phases == null ? null : deepClone(b.phases);
        phaseStepErrorRad = b.phaseStepErrorRad;
        modulation = b.modulation.length == 1 ? filled(b.modulation[0], directionsDeg.length) : b.modulation.clone();
        kFactors = b.kFactors == null ? filled(1, directionsDeg.length) : b.kFactors.clone();
        patterned = b.patterned;
        fixedPatternAdu = b.fixedPatternAdu;
        columnPatternAdu = b.columnPatternAdu;
        peakPhotons = b.peakPhotons;
        readNoise = b.readNoise;
        offset = b.offset;
        gain = b.gain;
        outOfFocusFraction = b.outOfFocusFraction;
        outOfFocusBlurNm = b.outOfFocusBlurNm;
        layerStrength = b.layerStrength.clone();
        layerDefocusUm = b.layerDefocusUm.clone();
        immersionIndex = Double.isNaN(b.immersionIndex) ? defaultImmersionIndex(b.na) : b.immersionIndex;
        sample = b.sample;
        beadDensity = b.beadDensity;
        filamentDensity = b.filamentDensity;
        frames = b.frames;
        driftNmPerFrame = b.driftNmPerFrame;
        bleachPerFrame = b.bleachPerFrame;
        bleachPerPlane = b.bleachPerPlane;
        driftNmPerPlane = b.driftNmPerPlane;
        angleBrightness = b.angleBrightness == null ? filled(1, directionsDeg.length) : b.angleBrightness.clone();
        seed = b.seed;
        objectSeed = b.objectSeed;
        objectView = b.objectView.clone();
        validate();
    }

    private void validate() {
        check(width >= 16 && height >= 16 && width <= 8192 && height <= 8192,
                "field " + width + "x" + height + " px is outside 16..8192 px per side");
        // Optics validates NA, wavelength and pixel size with the user-facing messages.
        Optics o = optics();
        check(kCyclesPerPx > 0 && kCyclesPerPx < 0.5,
                String.format(Locale.ROOT, "pattern frequency %.4f cycles/px is outside (0, 0.5): the camera cannot sample it", kCyclesPerPx));
        check(kCyclesPerPx < 2 * o.cutoffCyclesPerPx(), "pattern frequency is beyond twice the OTF cutoff: no light would reach the camera");
        check(directionsDeg.length >= 1 && directionsDeg.length <= 8, "need 1..8 pattern directions, got " + directionsDeg.length);
        check(directionJitterDeg >= 0 && directionJitterDeg <= 30, "direction jitter " + directionJitterDeg + " deg is outside 0..30");
        if (phases != null) {
            check(phases.length == directionsDeg.length, "explicit phases for " + phases.length + " angles, but " + directionsDeg.length + " directions");
            for (double[] p : phases) check(p.length == 3, "each angle needs exactly 3 phases");
        }
        check(phaseStepErrorRad >= 0 && phaseStepErrorRad <= 1, "phase step error " + phaseStepErrorRad + " rad is outside 0..1");
        check(modulation.length == directionsDeg.length, "give one modulation or one per angle (" + directionsDeg.length + ")");
        for (double m : modulation) check(m > 0 && m <= 1, "modulation " + m + " is outside (0, 1]");
        check(kFactors.length == directionsDeg.length, "give one |k| factor per angle (" + directionsDeg.length + ")");
        for (double f : kFactors) {
            check(f >= 0.5 && f <= 1.5, "|k| factor " + f + " is outside 0.5..1.5");
            check(f * kCyclesPerPx < 0.5, String.format(Locale.ROOT, "|k| factor %.3f puts the pattern at %.4f cycles/px, beyond the camera's Nyquist frequency", f, f * kCyclesPerPx));
        }
        check(fixedPatternAdu >= 0 && fixedPatternAdu <= 1000 && columnPatternAdu >= 0 && columnPatternAdu <= 1000,
                "fixed-pattern noise " + fixedPatternAdu + " / " + columnPatternAdu + " ADU is outside 0..1000");
        check(peakPhotons >= 1 && peakPhotons <= 1e6, "peak photons " + peakPhotons + " is outside 1..1e6");
        check(readNoise >= 0 && readNoise <= 100, "read noise " + readNoise + " e- is outside 0..100");
        check(offset >= 0 && offset <= 10000, "camera offset " + offset + " ADU is outside 0..10000");
        check(gain > 0 && gain <= 100, "gain " + gain + " ADU/e- is outside (0, 100]");
        check(outOfFocusFraction >= 0 && outOfFocusFraction <= 100, "out-of-focus fraction " + outOfFocusFraction + " is outside 0..100");
        check(outOfFocusBlurNm > 0 && outOfFocusBlurNm <= 20000, "out-of-focus blur " + outOfFocusBlurNm + " nm is outside (0, 20000]");
        check(immersionIndex >= 1 && immersionIndex <= 2 && immersionIndex > na,
                String.format(Locale.ROOT, "immersion index %.3f must be in 1..2 and above the NA %.3f", immersionIndex, na));
        check(layerStrength.length <= 8, "at most 8 defocused layers, got " + layerStrength.length);
        double maxUm = DefocusOtf.maxDefocusNm(na, immersionIndex, emissionNm) / 1000;
        for (int i = 0; i < layerStrength.length; i++) {
            check(layerStrength[i] >= 0 && layerStrength[i] <= 100, "layer strength " + layerStrength[i] + " is outside 0..100 (x the in-focus light)");
            check(Math.abs(layerDefocusUm[i]) <= maxUm, String.format(Locale.ROOT,
                    "layer defocus %.2f um is beyond %.1f um, the deepest these optics are computed for: use the far-defocus layer (out-of-focus) for deeper haze",
                    layerDefocusUm[i], maxUm));
        }
        check(sample != null, "choose a sample type");
        check(beadDensity >= 0 && filamentDensity >= 0, "densities must not be negative");
        check(frames >= 1 && frames <= 10000, "frames " + frames + " is outside 1..10000");
        check(driftNmPerFrame >= 0 && driftNmPerFrame <= 1000, "drift " + driftNmPerFrame + " nm/frame is outside 0..1000");
        check(bleachPerFrame >= 0 && bleachPerFrame < 1, "bleaching " + bleachPerFrame + " per frame is outside 0..1");
        check(objectView[2] > 0.5 && objectView[2] < 2, "object magnification " + objectView[2] + " is outside 0.5..2");
        check(bleachPerPlane >= 0 && bleachPerPlane < 0.5, "bleaching " + bleachPerPlane + " per raw plane is outside 0..0.5");
        check(driftNmPerPlane >= 0 && driftNmPerPlane <= 1000, "drift " + driftNmPerPlane + " nm/plane is outside 0..1000");
        check(angleBrightness.length == directionsDeg.length, "give one illumination brightness per angle (" + directionsDeg.length + ")");
        for (double v : angleBrightness) check(v > 0 && v <= 10, "illumination brightness " + v + " is outside (0, 10]");
    }

    private static void check(boolean ok, String message) {
        if (!ok) throw new IllegalArgumentException(message);
    }

    private static double[] filled(double v, int n) {
        double[] a = new double[n];
        Arrays.fill(a, v);
        return a;
    }

    private static double[][] deepClone(double[][] a) {
        double[][] c = new double[a.length][];
        for (int i = 0; i < a.length; i++) c[i] = a[i].clone();
        return c;
    }

    private String layersText() {
        if (layerStrength.length == 0) return "";
        StringBuilder t = new StringBuilder(", defocused layers=");
        for (int i = 0; i < layerStrength.length; i++)
            t.append(i == 0 ? "" : "; ").append(String.format(Locale.ROOT, "%.2f x at %.2f um", layerStrength[i], layerDefocusUm[i]));
        return t.append(String.format(Locale.ROOT, " (immersion %.3f)", immersionIndex)).toString();
    }

    public static Builder builder() { return new Builder(); }

    /**
     * Named presets: {@code tirf100x} (NA 1.49, 525 nm, 65 nm pixels, |k| = 1.04 x cutoff, the
     * gain 2.04 of thesis Table 2.1), {@code water60x} (NA 1.2, 600 nm, 108 nm pixels, 0.67 x
     * cutoff), {@code nyquist} (NA 1.49, 515 nm, 86.7 nm pixels, 182 nm period, close to the camera's
     * Nyquist frequency). The builder can then change size, photons, seed and so on.
     */
    public static Builder preset(String name) {
        String n = name.trim().toLowerCase(Locale.ROOT);
        if (n.equals("tirf100x")) return builder().optics(1.49, 525, 65).kFractionOfCutoff(1.04);
        if (n.equals("water60x")) return builder().optics(1.2, 600, 108).kFractionOfCutoff(0.67);
        if (n.equals("nyquist")) return builder().optics(1.49, 515, 86.7).kCyclesPerPx(86.7 / 182);
        throw new IllegalArgumentException("unknown preset '" + name + "': use one of " + String.join(", ", PRESETS));
    }

    public Builder toBuilder() {
        Builder b = new Builder();
        b.width = width;
        b.height = height;
        b.na = na;
        b.emissionNm = emissionNm;
        b.pixelNm = pixelNm;
        b.kCyclesPerPx = kCyclesPerPx;
        b.directionsDeg = directionsDeg.clone();
        b.directionJitterDeg = directionJitterDeg;
        b.phases = phases == null ? null : deepClone(phases);
        b.phaseStepErrorRad = phaseStepErrorRad;
        b.modulation = modulation.clone();
        b.kFactors = kFactors.clone();
        b.patterned = patterned;
        b.fixedPatternAdu = fixedPatternAdu;
        b.columnPatternAdu = columnPatternAdu;
        b.peakPhotons = peakPhotons;
        b.readNoise = readNoise;
        b.offset = offset;
        b.gain = gain;
        b.outOfFocusFraction = outOfFocusFraction;
        b.outOfFocusBlurNm = outOfFocusBlurNm;
        b.layerStrength = layerStrength.clone();
        b.layerDefocusUm = layerDefocusUm.clone();
        b.immersionIndex = immersionIndex;
        b.sample = sample;
        b.beadDensity = beadDensity;
        b.filamentDensity = filamentDensity;
        b.frames = frames;
        b.driftNmPerFrame = driftNmPerFrame;
        b.bleachPerFrame = bleachPerFrame;
        b.bleachPerPlane = bleachPerPlane;
        b.driftNmPerPlane = driftNmPerPlane;
        b.angleBrightness = angleBrightness.clone();
        b.seed = seed;
        b.objectSeed = objectSeed;
        b.objectView = objectView.clone();
        return b;
    }

    public Optics optics() { return new Optics(na, emissionNm, pixelNm); }

    public int width() { return width; }
    public int height() { return height; }
    public double na() { return na; }
    public double emissionNm() { return emissionNm; }
    public double pixelNm() { return pixelNm; }
    public double kCyclesPerPx() { return kCyclesPerPx; }
    public int nAngles() { return directionsDeg.length; }
    public double[] directionsDeg() { return directionsDeg.clone(); }
    public double directionJitterDeg() { return directionJitterDeg; }
    /** Explicit phases per angle, or null when they are drawn from the seed. */
    public double[][] phases() { return phases == null ? null : deepClone(phases); }
    public double phaseStepErrorRad() { return phaseStepErrorRad; }
    public double modulation(int angle) { return modulation[angle]; }
    /** |k| of an angle relative to kCyclesPerPx (1 = equal). */
    public double kFactor(int angle) { return kFactors[angle]; }
    /** False for pattern-free stacks: every plane is a widefield image (with its own noise). */
    public boolean patterned() { return patterned; }
    /** Camera offset of each pixel, the same in every plane: Gaussian spread per pixel and per column (ADU). */
    public double fixedPatternAdu() { return fixedPatternAdu; }
    public double columnPatternAdu() { return columnPatternAdu; }
    public double peakPhotons() { return peakPhotons; }
    public double readNoise() { return readNoise; }
    public double offset() { return offset; }
    public double gain() { return gain; }
    public double outOfFocusFraction() { return outOfFocusFraction; }
    public double outOfFocusBlurNm() { return outOfFocusBlurNm; }
    /** Number of defocused layers (each imaged with the defocused OTF under the same pattern). */
    public int layerCount() { return layerStrength.length; }
    /** Light of defocused layer i as a multiple of the in-focus light (the same total under uniform illumination). */
    public double layerStrength(int i) { return layerStrength[i]; }
    /** Distance of defocused layer i from the focal plane, um. */
    public double layerDefocusUm(int i) { return layerDefocusUm[i]; }
    /** Refractive index of the immersion medium (defocus phase of the layers). */
    public double immersionIndex() { return immersionIndex; }
    /** Total light of the defocused layers and the far-defocus layer, as a multiple of the in-focus light. */
    public double totalOutOfFocusStrength() {
        double t = outOfFocusFraction;
        for (double v : layerStrength) t += v;
        return t;
    }

    /** Water (1.333) for an NA up to 1.33, oil (1.518) above. */
    static double defaultImmersionIndex(double na) { return na <= 1.33 ? 1.333 : 1.518; }
    public Sample sample() { return sample; }
    public double beadDensity() { return beadDensity; }
    public double filamentDensity() { return filamentDensity; }
    public int frames() { return frames; }
    public double driftNmPerFrame() { return driftNmPerFrame; }
    public double bleachPerFrame() { return bleachPerFrame; }
    /** Fraction of the fluorescence bleached by each raw exposure, in acquisition order over the whole stack. */
    public double bleachPerPlane() { return bleachPerPlane; }
    /** Sample drift during each raw exposure (nm per plane, same direction as the per-frame drift). */
    public double driftNmPerPlane() { return driftNmPerPlane; }
    /** Illumination brightness of each angle relative to nominal (a polarisation or laser-power fault). */
    public double angleBrightness(int angle) { return angleBrightness[angle]; }
    public long seed() { return seed; }
    /** The object's own seed when set with {@link Builder#chromaticView}; null: the object follows the seed. */
    public Long objectSeed() { return objectSeed; }
    /** How this channel sees the object: shift x and y (raw px) and magnification about the field centre. */
    public double[] objectView() { return objectView.clone(); }

    /** Supersampling of the fine grid the images are formed on, per raw pixel and axis. */
    public int supersampling() {
        int n = Math.max(width, height);
        return n <= 256 ? 4 : n <= 512 ? 3 : 2;
    }

    @Override
    public String toString() {
        Optics o = optics();
        StringBuilder m = new StringBuilder();
        for (double v : modulation) m.append(m.length() == 0 ? "" : ", ").append(String.format(Locale.ROOT, "%.2f", v));
        return String.format(Locale.ROOT,
                "SimulationSettings[%dx%d px, NA=%.3f, emission=%.1f nm, pixel=%.2f nm, |k|=%.4f cycles/px (%.3f x cutoff, period %.1f nm), "
                        + "directions=%s deg +-%.1f, phases=%s, phase step error=%.3f rad, modulation=[%s], peak=%.0f photons, read noise=%.2f e-, "
                        + "offset=%.1f ADU, gain=%.3f ADU/e-, out-of-focus=%.2f x (blur %.0f nm)%s, sample=%s (beads %.3f/um2, filaments %.3f/um2), "
                        + "frames=%d, drift=%.1f nm/frame, bleaching=%.4f/frame, per plane: bleaching=%.4f, drift=%.1f nm, "
                        + "angle brightness=%s, |k| factors=%s, %s, fixed pattern=%.1f ADU per pixel, %.1f ADU per column, seed=%d%s]",
                width, height, na, emissionNm, pixelNm, kCyclesPerPx, kCyclesPerPx / o.cutoffCyclesPerPx(), pixelNm / kCyclesPerPx,
                Arrays.toString(directionsDeg), directionJitterDeg, phases == null ? "equidistant, random offset" : Arrays.deepToString(phases),
                phaseStepErrorRad, m, peakPhotons, readNoise, offset, gain, outOfFocusFraction, outOfFocusBlurNm, layersText(),
                sample.name().toLowerCase(Locale.ROOT), beadDensity, filamentDensity, frames, driftNmPerFrame, bleachPerFrame, bleachPerPlane, driftNmPerPlane,
                Arrays.toString(angleBrightness), Arrays.toString(kFactors), patterned ? "patterned" : "NO PATTERN (widefield planes)",
                fixedPatternAdu, columnPatternAdu, seed,
                objectSeed == null ? "" : String.format(Locale.ROOT, ", object seed=%d seen shifted (%.3f, %.3f) px and magnified %.5f",
                        objectSeed, objectView[0], objectView[1], objectView[2]));
    }

    /** Mutable builder; {@link #build()} validates. Defaults: the tirf100x preset at 256 px. */
    public static final class Builder {
        private int width = 256;
        private int height = 256;
        private double na = 1.49;
        private double emissionNm = 525;
        private double pixelNm = 65;
        private double kFractionOfCutoff = 1.04;
        private double kCyclesPerPx = Double.NaN;
        private double[] directionsDeg = {12, 72, 132};
        private double directionJitterDeg = 2;
        private double[][] phases;
        private double phaseStepErrorRad = 0;
        private double[] modulation = {0.8};

        private double[] kFactors;
        private boolean patterned = true;
        private double fixedPatternAdu = 0;
        private double columnPatternAdu = 0;
        private double peakPhotons = 2000;
        private double readNoise = 1.5;
        private double offset = 100;
        private double gain = 1;
        private double outOfFocusFraction = 0;
        private double outOfFocusBlurNm = 800;
        private double[] layerStrength = {};
        private double[] layerDefocusUm = {};
        private double immersionIndex = Double.NaN;
        private Sample sample = Sample.MIXED;
        private double beadDensity = 0.3;
        private double filamentDensity = 0.08;
        private int frames = 1;
        private double driftNmPerFrame = 0;
        private double bleachPerFrame = 0;
        private double bleachPerPlane = 0;
        private double driftNmPerPlane = 0;
        private double[] angleBrightness;
        private long seed = 1;
        private Long objectSeed;
        private double[] objectView = {0, 0, 1};

        public Builder size(int w, int h) { width = w; height = h; return this; }
        public Builder size(int n) { return size(n, n); }
        public Builder optics(double na, double emissionNm, double pixelNm) {
            this.na = na;
            this.emissionNm = emissionNm;
            this.pixelNm = pixelNm;
            return this;
        }
        /** Pattern frequency as a fraction of the OTF cutoff 2 NA / lambda. */
        public Builder kFractionOfCutoff(double f) { kFractionOfCutoff = f; kCyclesPerPx = Double.NaN; return this; }
        public Builder kCyclesPerPx(double k) { kCyclesPerPx = k; return this; }
        /** Nominal pattern directions; each gets a random offset of up to +-jitter from the seed. */
        public Builder directionsDeg(double... d) { directionsDeg = d.clone(); return this; }
        public Builder directionJitterDeg(double j) { directionJitterDeg = j; return this; }
        /** Exact directions: no random offset. */
        public Builder exactDirectionsDeg(double... d) { directionsDeg = d.clone(); directionJitterDeg = 0; return this; }
        /** Explicit phases (rad) per angle, 3 each; null draws equidistant phases with a random offset. */
        public Builder phases(double[][] p) { phases = p == null ? null : deepClone(p); return this; }
        /** Each drawn phase deviates from the equidistant step by a uniform error of up to +-e rad. */
        public Builder phaseStepErrorRad(double e) { phaseStepErrorRad = e; return this; }
        public Builder modulation(double... m) { modulation = m.clone(); return this; }
        /** |k| per angle as a factor of the pattern frequency (instruments differ by a few percent between angles). */
        public Builder kFactors(double... f) { kFactors = f.clone(); return this; }
        /** Without a pattern every plane is a widefield image: data estimation must refuse. */
        public Builder patterned(boolean p) { patterned = p; return this; }
        /** sCMOS-like fixed-pattern offsets, identical in every plane: Gaussian per pixel and per column, in ADU. */
        public Builder fixedPattern(double perPixelAdu, double perColumnAdu) { fixedPatternAdu = perPixelAdu; columnPatternAdu = perColumnAdu; return this; }
        public Builder peakPhotons(double p) { peakPhotons = p; return this; }
        public Builder readNoise(double e) { readNoise = e; return this; }
        public Builder offset(double adu) { offset = adu; return this; }
        public Builder gain(double aduPerElectron) { gain = aduPerElectron; return this; }
        /** Out-of-focus light as a multiple of the in-focus light, and the defocus blur (Gaussian sigma). */
        public Builder outOfFocus(double fraction, double blurNm) { outOfFocusFraction = fraction; outOfFocusBlurNm = blurNm; return this; }
        public Builder outOfFocus(double fraction) { outOfFocusFraction = fraction; return this; }
        /**
         * Adds a defocused layer: a second random object at defocusUm from focus, as bright as strength
         * x the in-focus object, illuminated by the same 2-beam pattern and imaged with the defocused
         * OTF ({@link DefocusOtf}), so its fringes are present but attenuated. Layers with strength 0 are
         * not added.
         */
        public Builder defocusedLayer(double strength, double defocusUm) {
            if (strength == 0) return this;
            layerStrength = Arrays.copyOf(layerStrength, layerStrength.length + 1);
            layerDefocusUm = Arrays.copyOf(layerDefocusUm, layerDefocusUm.length + 1);
            layerStrength[layerStrength.length - 1] = strength;
            layerDefocusUm[layerDefocusUm.length - 1] = defocusUm;
            return this;
        }
        /** Refractive index of the immersion medium; default water (1.333) up to NA 1.33, oil (1.518) above. */
        public Builder immersionIndex(double n) { immersionIndex = n; return this; }
        public Builder sample(Sample s) { sample = s; return this; }
        /** Beads and filaments per square micrometre. */
        public Builder densities(double beadsPerUm2, double filamentsPerUm2) { beadDensity = beadsPerUm2; filamentDensity = filamentsPerUm2; return this; }
        public Builder frames(int n) { frames = n; return this; }
        public Builder drift(double nmPerFrame) { driftNmPerFrame = nmPerFrame; return this; }
        public Builder bleaching(double fractionPerFrame) { bleachPerFrame = fractionPerFrame; return this; }
        /** Bleaching by every raw exposure: plane g of the stack (acquisition order) gets (1 - f)^g of the light. */
        public Builder bleachingPerPlane(double fraction) { bleachPerPlane = fraction; return this; }
        /** Drift during the acquisition of each raw plane (phases of one angle no longer see the same object). */
        public Builder driftPerPlane(double nm) { driftNmPerPlane = nm; return this; }
        /** Illumination brightness per angle relative to nominal, e.g. (1, 0.7, 1); null for all equal. */
        public Builder angleBrightness(double... b) { angleBrightness = b == null ? null : b.clone(); return this; }
        public Builder seed(long s) { seed = s; return this; }
        /**
         * One colour channel of a multi-colour acquisition: the object is drawn from its own seed
         * (the same in every channel, while pattern and noise follow the seed) and seen shifted by
         * (dx, dy) raw px and magnified about the field centre, as chromatic offsets do.
         */
        public Builder chromaticView(long objectSeed, double dx, double dy, double magnification) {
            this.objectSeed = objectSeed;
            objectView = new double[] {dx, dy, magnification};
            return this;
        }
        public SimulationSettings build() { return new SimulationSettings(this); }
    }
}
