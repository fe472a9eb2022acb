package org.lagsim.cli;

import org.lagsim.ij.PluginTimings;
import org.lagsim.recon.FilterSettings;
import org.lagsim.simulate.SimulatedStack;

import java.io.PrintStream;

/**
 * The Fiji commands' code path timed in this process (the ImageJ side is {@link PluginTimings}): a
 * raw ImagePlus through IjReconstruction (as Fast LAG SIM and the LAG SIM dialog run it) with
 * JTransforms left at its own threading, as Fiji leaves it, and the Parameter chooser's repeated
 * Test! on a 256 px region.
 */
final class PluginPath {
    private PluginPath() {}

    static void measure(PrintStream out, Benchmark b, SimulatedStack stack, FilterSettings filters, int warmup, int reps) {
        int n = stack.nFrames(), size = stack.width();
        PluginTimings fiji = new PluginTimings(stack, filters);
        double[] t = new double[warmup + reps];
        for (int i = 0; i < t.length; i++) t[i] = fiji.perFrameMs();
        Measure.Times perFrame = new Measure.Times(java.util.Arrays.copyOfRange(t, warmup, t.length));
        out.println(b.line("Fiji path: per frame of an " + n + "-frame run", size, perFrame));
        double cli = b.warm("Wiener out per frame, 2 threads");
        if (size == 512 && !Double.isNaN(cli) && filters.equals(FilterSettings.DEFAULT))
            b.target("Fiji path vs command line, per 512 px frame (x)", perFrame.median() / cli, 1.1, "x");
        fiji.firstParameterTest();
        int[] test = {0};
        Measure.Times tc = Measure.time(warmup, reps, () -> fiji.parameterTest(test[0]++));
        out.println(b.line("Parameter chooser: Test! again, 256 px region", size, tc));
        out.println(b.line("Parameter chooser: the same, process CPU time", size,
                Measure.cpuTime(0, reps, () -> fiji.parameterTest(test[0]++))));
        b.target("Parameter chooser Test! after the first, 256 px region (ms)", tc.median(), 30, "ms");
    }
}
