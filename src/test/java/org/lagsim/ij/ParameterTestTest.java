package org.lagsim.ij;

import ij.ImagePlus;
import ij.ImageStack;
import ij.process.FloatProcessor;
import org.junit.jupiter.api.Test;
import org.lagsim.recon.FilterScheme;
import org.lagsim.recon.FilterSettings;
import org.lagsim.recon.ReconstructionPlan;
import org.lagsim.simulate.SimulatedStack;
import org.lagsim.simulate.SimulationSettings;
import org.lagsim.simulate.Simulator;

import java.awt.Rectangle;

import static org.junit.jupiter.api.Assertions.*;

/** The Parameter chooser keeps the pattern of the tested frame between tests, and only while it is valid. */
class ParameterTestTest {
    private static final SimulatedStack STACK = Simulator.simulate(SimulationSettings.preset("tirf100x").size(128).seed(5).build());

    private static ImagePlus image() {
        ImageStack st = new ImageStack(128, 128);
        for (float[] p : STACK.framePlanes(0)) st.addSlice(new FloatProcessor(128, 128, p.clone()));
        ImagePlus imp = new ImagePlus("raw", st);
        imp.setDimensions(1, 9, 1);
        return imp;
    }

    private static LagSimSettings settings(double wiener) {
        return LagSimSettings.custom(STACK.optics(), STACK.cameraOffset(), FilterSettings.builder().wienerParameter(wiener).build());
    }

    @Test
    void aSecondTestOfTheSameFrameKeepsThePatternAndMatchesAFreshReconstruction() {
        ImagePlus imp = image();
        ParameterTest.Outcome first = ParameterTest.run(imp, settings(0.05), 1, 1, 1, null);
        assertFalse(first.keptEstimate);
        ParameterTest.Outcome second = ParameterTest.run(imp, settings(0.2), 1, 1, 1, null);
        assertTrue(second.keptEstimate, "only the Wiener parameter changed");
        assertEquals(0.2, second.estimate.filters.wienerParameter());
        float[] fresh = ReconstructionPlan.create(128, 128, settings(0.2).optics(STACK.optics().emissionNm()), first.estimate.parameters,
                settings(0.2).filters).reconstruct(STACK.frame(0), STACK.cameraOffset());
        assertArrayEquals(fresh, second.pixels, "a kept plan with a new Wiener parameter gives the fresh plan's result");
    }

    @Test
    void anotherRegionOrChangedPixelsMakeANewEstimate() {
        ImagePlus imp = image();
        ParameterTest.run(imp, settings(0.05), 1, 1, 1, null);
        assertFalse(ParameterTest.run(imp, settings(0.05), 1, 1, 1, new Rectangle(0, 0, 100, 100)).keptEstimate, "region changed");
        assertTrue(ParameterTest.run(imp, settings(0.1), 1, 1, 1, new Rectangle(0, 0, 100, 100)).keptEstimate);
        imp.getStack().getProcessor(4).putPixelValue(50, 50, 5000);
        assertFalse(ParameterTest.run(imp, settings(0.1), 1, 1, 1, new Rectangle(0, 0, 100, 100)).keptEstimate, "pixels changed");
        LagSimSettings other = settings(0.1);
        other.customNa = 1.4;
        assertFalse(ParameterTest.run(imp, other, 1, 1, 1, new Rectangle(0, 0, 100, 100)).keptEstimate, "optics changed");
    }

    @Test
    void aPlanForOtherFiltersEqualsAFreshPlan() {
        ReconstructionPlan base = ReconstructionPlan.create(128, 128, STACK.optics(), STACK.parameters(), FilterSettings.DEFAULT);
        FilterSettings[] others = {
                FilterSettings.builder().wienerParameter(0.3).apoCutoff(1.5).apoStrength(0.5).build(),
                FilterSettings.builder().attenuation(true).build(),
                FilterSettings.builder().scheme(FilterScheme.RL_WIENER).rlSteps(3).build(),
                FilterSettings.builder().scheme(FilterScheme.RL).build()};
        for (FilterSettings f : others) {
            float[] kept = base.withFilters(f).reconstruct(STACK.frame(0), STACK.cameraOffset());
            float[] fresh = ReconstructionPlan.create(128, 128, STACK.optics(), STACK.parameters(), f).reconstruct(STACK.frame(0), STACK.cameraOffset());
            assertArrayEquals(fresh, kept, f.toString());
        }
    }
}
