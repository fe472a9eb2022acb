package org.lagsim.estimate;

import org.lagsim.simulate.SimulatedStack;
import org.lagsim.simulate.SimulationSettings;
import org.lagsim.simulate.Simulator;

/** Scratch timing loop for profiling (not a test). */
public final class EstimationTiming {
    public static void main(String[] args) {
        int size = args.length > 0 ? Integer.parseInt(args[0]) : 512;
        int reps = args.length > 1 ? Integer.parseInt(args[1]) : 10;
        SimulatedStack s = Simulator.simulate(SimulationSettings.preset("tirf100x").size(size).seed(size).build());
        for (int i = 0; i < reps; i++) {
            long t0 = System.nanoTime();
            IlluminationEstimator.estimate(s.frame(0), s.optics(), s.cameraOffset(), EstimationSettings.DEFAULT);
            System.out.printf("run %d: %.1f ms%n", i, (System.nanoTime() - t0) / 1e6);
        }
    }
}
