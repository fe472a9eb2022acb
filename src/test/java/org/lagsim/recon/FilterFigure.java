package org.lagsim.recon;

import org.lagsim.simulate.Metrics;
import org.lagsim.simulate.SimulatedStack;
import org.lagsim.simulate.SimulationSettings;
import org.lagsim.simulate.Simulator;

import javax.imageio.ImageIO;
import java.awt.image.BufferedImage;
import java.io.File;
import java.io.IOException;
import java.util.Arrays;

/**
 * Writes docs/images/filters-comparison.png: one simulated sample (the simulator's water60x
 * preset, beads and filaments under an out-of-focus layer 3x as bright as the in-focus signal,
 * defocus blur sigma 1.5 um, peak 300 photons) shown, left to right, as the band-limited in-focus
 * truth, widefield, Wiener out, RL out, and RL in + Wiener out with OTF attenuation (the thesis'
 * HeLa parameter set). Each panel is scaled to its own 0.1-99.9 % range. Not a test; run from
 * the repository root: java -cp target/test-classes:target/classes:&lt;deps&gt; org.lagsim.recon.FilterFigure
 */
public final class FilterFigure {
    private FilterFigure() {}

    public static void main(String[] args) throws IOException {
        int size = 192, n2 = 2 * size, gap = 6;
        File out = new File(args.length > 0 ? args[0] : "docs/images/filters-comparison.png");
        SimulatedStack s = Simulator.simulate(SimulationSettings.preset("water60x").size(size).sample(SimulationSettings.Sample.MIXED)
                .peakPhotons(300).outOfFocus(3, 1500).seed(7).build());
        double support = s.optics().cutoffCyclesPerPx() + s.parameters().angle(0).kMagnitude();
        float[] truth = Metrics.bandLimit(s.truth(0), n2, n2, 2, f -> f < support ? 1 : 0);
        FilterSettings wiener = FilterSettings.DEFAULT;
        FilterSettings rl = FilterSettings.builder().scheme(FilterScheme.RL).build();
        FilterSettings att = FilterSettings.builder().scheme(FilterScheme.RL_WIENER).wienerParameter(0.03).apoCutoff(1.6).apoStrength(0.8)
                .attenuation(true).attStrength(0.995).attFwhm(1.2).build();
        float[][] panels = {
            truth,
            Metrics.upsample2x(Widefield.sum(s.frame(0)), size, size),
            reconstruct(s, wiener),
            reconstruct(s, rl),
            reconstruct(s, att),
        };
        BufferedImage img = new BufferedImage(panels.length * n2 + (panels.length - 1) * gap, n2, BufferedImage.TYPE_BYTE_GRAY);
        for (int p = 0; p < panels.length; p++) {
            float[] v = panels[p];
            float[] sorted = v.clone();
            Arrays.sort(sorted);
            float lo = sorted[(int) (0.001 * (sorted.length - 1))], hi = sorted[(int) (0.999 * (sorted.length - 1))];
            int x0 = p * (n2 + gap);
            for (int y = 0; y < n2; y++)
                for (int x = 0; x < n2; x++) {
                    int g = (int) Math.round(255 * (v[y * n2 + x] - lo) / (hi - lo));
                    g = Math.max(0, Math.min(255, g));
                    img.getRaster().setSample(x0 + x, y, 0, g);
                }
            if (p < panels.length - 1)
                for (int y = 0; y < n2; y++) for (int x = 0; x < gap; x++) img.getRaster().setSample(x0 + n2 + x, y, 0, 255);
        }
        File dir = out.getAbsoluteFile().getParentFile();
        if (!dir.isDirectory() && !dir.mkdirs()) throw new IOException("cannot create " + dir);
        ImageIO.write(img, "png", out);
        System.out.println("wrote " + out);
    }

    private static float[] reconstruct(SimulatedStack s, FilterSettings fs) {
        return ReconstructionPlan.create(s.width(), s.height(), s.optics(), s.parameters(), fs).reconstruct(s.frame(0), s.cameraOffset());
    }
}
