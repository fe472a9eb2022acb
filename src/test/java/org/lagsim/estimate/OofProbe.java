package org.lagsim.estimate;

import org.lagsim.model.IlluminationParameters;
import org.lagsim.model.SimFrame;
import org.lagsim.recon.Background;
import org.lagsim.simulate.SimulatedStack;
import org.lagsim.simulate.SimulationSettings;
import org.lagsim.simulate.Simulator;

public class OofProbe {
    public static void main(String[] args) {
        for (double ph : new double[] {2000, 100000}) {
            for (long seed = 41; seed <= 42; seed++) {
                SimulatedStack s = Simulator.simulate(SimulationSettings.preset("water60x").size(128).seed(seed).peakPhotons(ph).build());
                SimFrame f = s.frame(0);
                double bg = Background.estimate(f);
                IlluminationParameters est = IlluminationEstimator.estimate(f, s.optics(), bg, EstimationSettings.DEFAULT);
                OutOfFocusLight m = OutOfFocusLight.measure(f, s.optics(), bg, est);
                OutOfFocusLight t = OutOfFocusLight.measure(f, s.optics(), s.cameraOffset(), s.parameters());
                System.out.printf("photons %.0f seed %d: above floor %.3f flux %.3f; true params %.3f %.3f%n", ph, seed, m.fraction(), m.fluxFraction(), t.fraction(), t.fluxFraction());
            }
        }
    }
}
