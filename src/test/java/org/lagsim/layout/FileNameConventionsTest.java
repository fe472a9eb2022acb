package org.lagsim.layout;

import org.junit.jupiter.api.Test;
import org.lagsim.optics.Lens;
import org.lagsim.optics.SlmMode;

import java.util.Arrays;
import java.util.Collections;

import static org.junit.jupiter.api.Assertions.*;

class FileNameConventionsTest {
    @Test
    void laserTokensGiveEmissionsPerChannel() {
        assertEquals(Arrays.asList(525.0, 600.0), FileNameConventions.emissions("/data/hela_488_561_z3.tif"));
        assertEquals(Collections.singletonList(676.0), FileNameConventions.emissions("cos7-640nm.tiff"));
    }

    @Test
    void numbersThatAreNotLaserLinesOrPartOfWordsAreIgnored() {
        assertTrue(FileNameConventions.emissions("cell_0488x_200.tif").isEmpty());
        assertTrue(FileNameConventions.emissions("run1488.tif").isEmpty());
    }

    @Test
    void lensAndModeTokens() {
        assertEquals(Lens.TIRF_100X, FileNameConventions.lens("actin_100x_tsim_488.tif"));
        assertEquals(Lens.WATER_60X, FileNameConventions.lens("HeLa 60X stack.tif"));
        assertNull(FileNameConventions.lens("beads.tif"));
        assertEquals(SlmMode.TIRF_SIM, FileNameConventions.slmMode("actin_100x_tsim_488.tif"));
        assertNull(FileNameConventions.slmMode("actin_100x_488.tif"));
        assertEquals("a.b_SIM", FileNameConventions.baseName("dir/a.b_SIM.ome.tif"));
    }
}
