package org.lagsim.cli;

import ij.ImagePlus;
import ij.ImageStack;
import ij.process.FloatProcessor;
import org.lagsim.batch.Cancellation;
import org.lagsim.batch.ProgressListener;
import org.lagsim.batch.StackReconstruction;
import org.lagsim.ij.IjReconstruction;
import org.lagsim.ij.LagSimSettings;
import org.lagsim.ij.ParameterTest;
import org.lagsim.optics.Lens;
import org.lagsim.recon.FilterSettings;
import org.lagsim.simulate.SimulatedStack;
import pl.edu.icm.jlargearrays.ConcurrencyUtils;

import java.awt.Rectangle;
import java.io.PrintStream;

/**
 * The Fiji commands' code path timed in this process: a raw ImagePlus through IjReconstruction
 * (as Fast LAG SIM and the LAG SIM dialog run it) with JTransforms left at its own threading, as
 * Fiji leaves it, and the Parameter chooser's repeated Test! on a 256 px region.
 */
final class PluginPath {
    private PluginPath() {}

    static void measure(PrintStream out, Benchmark b, SimulatedStack stack, FilterSettings filters, int warmup, int reps) {
        int n = stack.nFrames(), size = stack.width();
        LagSimSettings s = new LagSimSettings();
        s.lens = Lens.CUSTOM;
        s.customNa = stack.optics().na();
        s.customPixelNm = stack.optics().pixelNm();
        s.emissions = String.valueOf(stack.optics().emissionNm());
        s.filters = filters;
        s.background = stack.cameraOffset();
        s.estimationSlice = 1;
        s.estimationFrame = 1;
        ImagePlus all = image(stack, n);
        int threads = ConcurrencyUtils.getNumberOfThreads();
        ConcurrencyUtils.setNumberOfThreads(ConcurrencyUtils.getNumberOfProcessors());
        Measure.Times perFrame;
        try {
            // Per frame from the progress events, first to last frame done: the estimation before
            // the frames (which varies from run to run more than a frame costs) stays out.
            double[] t = new double[warmup + reps];
            for (int i = 0; i < t.length; i++) t[i] = perFrameMs(all, s);
            perFrame = new Measure.Times(java.util.Arrays.copyOfRange(t, warmup, t.length));
            out.println(b.line("Fiji path: per frame of an " + n + "-frame run", size, perFrame));
        } finally {
            ConcurrencyUtils.setNumberOfThreads(threads);
        }
        ImagePlus one = image(stack, 1);
        double cli = b.warm("Wiener out per frame, 2 threads");
        if (size == 512 && !Double.isNaN(cli) && filters.equals(FilterSettings.DEFAULT))
            b.target("Fiji path vs command line, per 512 px frame (x)", perFrame.median() / cli, 1.1, "x");
        // As a user does: each Test! with another Wiener parameter, on the frame tested first.
        Rectangle roi = new Rectangle((size - 256) / 2, (size - 256) / 2, 256, 256);
        ParameterTest.run(one, s, 1, 1, 1, roi);
        LagSimSettings[] tests = {s.copy(), s.copy()};
        tests[0].filters = filters.toBuilder().wienerParameter(filters.wienerParameter() * 2).build();
        tests[1].filters = filters;
        int[] test = {0};
        Measure.Times tc = Measure.time(warmup, reps, () -> ParameterTest.run(one, tests[test[0]++ % 2], 1, 1, 1, roi));
        out.println(b.line("Parameter chooser: Test! again, 256 px region", size, tc));
        out.println(b.line("Parameter chooser: the same, process CPU time", size,
                Measure.cpuTime(0, reps, () -> ParameterTest.run(one, tests[test[0]++ % 2], 1, 1, 1, roi))));
        b.target("Parameter chooser Test! after the first, 256 px region (ms)", tc.median(), 30, "ms");
    }

    /** One run through IjReconstruction; the time between the first and the last frame done, per frame. */
    private static double perFrameMs(ImagePlus imp, LagSimSettings s) {
        long[] firstLast = {-1, -1};
        ProgressListener times = new ProgressListener() {
            @Override
            public synchronized void progress(double fraction, double etaSeconds, String status) {
                if (!status.startsWith("reconstructed")) return;
                long now = System.nanoTime();
                if (firstLast[0] < 0) firstLast[0] = now;
                firstLast[1] = now;
            }

            @Override
            public void log(String line) {}
        };
        try {
            IjReconstruction.reconstruct(imp, s, false, null, false, StackReconstruction.QualityGate.ALWAYS, times, Cancellation.NEVER);
        } catch (java.io.IOException e) {
            throw new java.io.UncheckedIOException(e);
        }
        return (firstLast[1] - firstLast[0]) / 1e6 / (imp.getNFrames() - 1);
    }

    /** The first frames of the stack as a raw ImagePlus: 9 slices (the angle/phase planes) x frames. */
    private static ImagePlus image(SimulatedStack stack, int frames) {
        ImageStack st = new ImageStack(stack.width(), stack.height());
        for (int t = 0; t < frames; t++)
            for (float[] plane : stack.framePlanes(t)) st.addSlice(new FloatProcessor(stack.width(), stack.height(), plane.clone()));
        ImagePlus imp = new ImagePlus("benchmark raw", st);
        imp.setDimensions(1, 9, frames);
        imp.getCalibration().pixelWidth = stack.optics().pixelNm() / 1000;
        imp.getCalibration().pixelHeight = stack.optics().pixelNm() / 1000;
        imp.getCalibration().setUnit("um");
        return imp;
    }
}
