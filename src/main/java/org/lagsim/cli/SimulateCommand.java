package org.lagsim.cli;

import org.lagsim.estimate.ParametersJson;
import org.lagsim.ij.TiffIO;
import org.lagsim.simulate.SimulatedStack;
import org.lagsim.simulate.SimulationSettings;
import org.lagsim.simulate.Simulator;

import java.io.File;
import java.io.IOException;
import java.io.PrintStream;
import java.util.Locale;

/** The simulate command: a raw stack, its 2x-grid truth and its parameters, from a preset. */
final class SimulateCommand implements Command {
    @Override public String name() { return "simulate"; }

    @Override public String summary() { return "make a raw SIM stack with known truth and parameters"; }

    @Override
    public Options options() {
        return new Options("simulate", "Writes DIR/raw.tif (9 planes per frame), DIR/truth.tif (2x grid) and DIR/params.json.")
                .value("--preset", "NAME", "tirf100x (default), water60x or nyquist")
                .value("--size", "PX", "square field size (default 256)")
                .value("--width", "PX", "field width (overrides --size)")
                .value("--height", "PX", "field height (overrides --size)")
                .value("--frames", "N", "time frames (default 1)")
                .value("--photons", "P", "peak photons of the in-focus signal (default 2000)")
                .value("--seed", "S", "random seed (default 1)")
                .value("--sample", "TYPE", "beads, filaments, mixed (default) or line-pairs (a resolution target)")
                .value("--modulation", "M", "modulation depth of every angle (default 0.8)")
                .value("--out-of-focus", "F", "far-defocus haze (unmodulated) as a multiple of the in-focus light (default 0)")
                .value("--layer", "S@Z[,S@Z...]", "defocused layers: strength S (x the in-focus light) at Z um from focus, e.g. 1@2,0.5@5")
                .value("--immersion", "N", "immersion refractive index for the layers' defocus (default 1.333 up to NA 1.33, else 1.518)")
                .value("--read-noise", "E", "camera read noise in electrons (default 1.5)")
                .value("--offset", "ADU", "camera offset (default 100)")
                .value("--drift", "NM", "sample drift per frame in nm (default 0)")
                .value("--bleach", "F", "fraction bleached per frame (default 0)")
                .flag("--float", "write raw.tif as 32-bit float instead of 16-bit")
                .value("--out", "DIR", "output folder (required)");
    }

    /** Parses "S@Z,S@Z": strength (x in-focus light) at defocus Z um. */
    static java.util.List<double[]> layers(String text, String usage) throws CliException {
        java.util.List<double[]> out = new java.util.ArrayList<>();
        for (String item : text.split(",")) {
            String[] parts = item.trim().split("@");
            try {
                if (parts.length != 2) throw new NumberFormatException();
                out.add(new double[] {Double.parseDouble(parts[0].trim()), Double.parseDouble(parts[1].trim())});
            } catch (NumberFormatException e) {
                throw CliException.usage("--layer expects STRENGTH@DEFOCUS_UM items separated by commas, e.g. 1@2,0.5@5; got '" + item.trim() + "'", usage);
            }
        }
        return out;
    }

    @Override
    public void run(Options.Parsed p, PrintStream out) throws CliException, IOException {
        File dir = new File(p.required("--out"));
        int size = p.integer("--size", 256);
        SimulationSettings.Builder b = SimulationSettings.preset(p.string("--preset", "tirf100x"))
                .size(p.integer("--width", size), p.integer("--height", size))
                .frames(p.integer("--frames", 1))
                .peakPhotons(p.number("--photons", 2000))
                .seed(p.integer("--seed", 1))
                .readNoise(p.number("--read-noise", 1.5))
                .offset(p.number("--offset", 100))
                .outOfFocus(p.number("--out-of-focus", 0))
                .drift(p.number("--drift", 0))
                .bleaching(p.number("--bleach", 0));
        if (p.has("--sample")) b.sample(SimulationSettings.Sample.parse(p.string("--sample", "")));
        if (p.has("--modulation")) b.modulation(p.number("--modulation", 0.8));
        if (p.has("--immersion")) b.immersionIndex(p.number("--immersion", 1.333));
        if (p.has("--layer")) for (double[] l : layers(p.string("--layer", ""), p.usage())) b.defocusedLayer(l[0], l[1]);
        SimulationSettings s = b.build();
        long t0 = System.nanoTime();
        SimulatedStack stack = Simulator.simulate(s);
        double seconds = (System.nanoTime() - t0) / 1e9;
        if (!dir.isDirectory() && !dir.mkdirs()) throw CliException.input("cannot create folder " + dir + ": check the path and permissions");
        int w = s.width(), h = s.height();
        float max = 0;
        for (float[] plane : stack.rawPlanes()) for (float v : plane) max = Math.max(max, v);
        File raw = new File(dir, "raw.tif");
        boolean asFloat = p.flag("--float") || max > 65535;
        if (asFloat) TiffIO.writeFloat(raw, stack.rawPlanes(), w, h, s.pixelNm());
        else TiffIO.writeUint16(raw, stack.rawPlanes(), w, h, s.pixelNm());
        float[][] truths = new float[s.frames()][];
        for (int t = 0; t < truths.length; t++) truths[t] = stack.truth(t);
        TiffIO.writeFloat(new File(dir, "truth.tif"), truths, 2 * w, 2 * h, s.pixelNm() / 2);
        if (s.totalOutOfFocusStrength() > 0)
            TiffIO.writeFloat(new File(dir, "out-of-focus.tif"), new float[][] {stack.outOfFocus2x()}, 2 * w, 2 * h, s.pixelNm() / 2);
        ParametersJson.write(stack.parameters(), s.optics(), new File(dir, "params.json").toPath());
        out.println(s);
        out.println(Report.format(stack.parameters(), s.optics()));
        if (s.totalOutOfFocusStrength() > 0)
            out.printf(Locale.ROOT, "simulated out-of-focus fraction %.3f (light the pattern does not modulate as in-focus light)%n", stack.outOfFocusFraction());
        out.printf(Locale.ROOT, "simulated %d frame(s) of %dx%d px in %.2f s%n", s.frames(), w, h, seconds);
        out.println("wrote " + raw + " (" + stack.rawPlanes().length + " planes, " + (asFloat ? "32-bit float" : "16-bit") + ", ADU, offset "
                + s.offset() + "), " + new File(dir, "truth.tif") + " (2x grid), " + new File(dir, "params.json"));
    }
}
