package org.lagsim.estimate;

import org.lagsim.model.IlluminationParameters;
import org.lagsim.model.SimFrame;
import org.lagsim.recon.Background;
import org.lagsim.simulate.SimulatedStack;
import org.lagsim.simulate.SimulationSettings;
import org.lagsim.simulate.Simulator;

public class OofProbe {
    public static void main(String[] args) {
        String preset = args.length > 0 ? args[0] : "water60x";
        int size = args.length > 1 ? Integer.parseInt(args[1]) : 128;
        for (double z : new double[] {1, 2, 5, -1}) {
            for (double st : new double[] {0, 0.3, 1, 3}) {
                for (long seed = 1; seed <= 2; seed++) {
                    SimulationSettings.Builder b = SimulationSettings.preset(preset).size(size).seed(seed).peakPhotons(1000);
                    if (z < 0) b.outOfFocus(st); else b.defocusedLayer(st, z);
                    SimulatedStack s = Simulator.simulate(b.build());
                    SimFrame f = s.frame(0);
                    IlluminationParameters est = IlluminationEstimator.estimate(f, s.optics(), s.cameraOffset(), EstimationSettings.DEFAULT);
                    OutOfFocusLight t = OutOfFocusLight.measure(f, s.optics(), s.cameraOffset(), s.parameters());
                    OutOfFocusLight e = OutOfFocusLight.measure(f, s.optics(), s.cameraOffset(), est);
                    double bg = Background.estimate(f);
                    OutOfFocusLight eb = OutOfFocusLight.measure(f, s.optics(), bg, est);
                    System.out.printf("%s z=%s s=%.1f seed %d: sim %.3f  true-params %.3f  est %.3f  est+bg(%.1f) %.3f  m_est %.2f%n", preset, z < 0 ? "far" : z, st, seed,
                            s.outOfFocusFraction(), t.fraction(), e.fraction(), bg, eb.fraction(), est.angle(0).modulation());
                }
            }
        }
    }
}
