package org.lagsim.cli;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lagsim.ij.TiffIO;
import org.lagsim.simulate.SimulatedStack;
import org.lagsim.simulate.SimulationSettings;
import org.lagsim.simulate.Simulator;

import java.io.File;
import java.nio.file.Path;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/** reconstruct's --sectioning: auto by default, the user's --filter/--attenuation or --sectioning wins, thin data keep today's result. */
class SectioningCliTest {
    @TempDir
    Path dir;

    private File stack(String name, SimulationSettings s) throws Exception {
        SimulatedStack st = Simulator.simulate(s);
        File f = dir.resolve(name).toFile();
        TiffIO.writeUint16(f, st.rawPlanes(), s.width(), s.height(), s.pixelNm());
        return f;
    }

    private MainTest.Result reconstruct(File in, String out, String... extra) {
        String[] base = {"reconstruct", "--input", in.getPath(), "--output", dir.resolve(out).toString(), "--na", "1.2", "--emission", "600", "--threads", "1"};
        String[] all = java.util.Arrays.copyOf(base, base.length + extra.length);
        System.arraycopy(extra, 0, all, base.length, extra.length);
        return MainTest.run(all);
    }

    private float[] read(String out) throws Exception { return TiffIO.read(dir.resolve(out).toFile()).planes()[0]; }

    @Test
    void thickDataGetSectioningByDefaultAndTheUserChoiceStands() throws Exception {
        File thick = stack("thick.tif", SimulationSettings.preset("water60x").size(128).seed(51).defocusedLayer(2, 3).build());
        MainTest.Result r = reconstruct(thick, "auto.tif");
        assertEquals(0, r.code(), r.err());
        assertTrue(r.out().contains("optical sectioning on (RL in + Wiener out, attenuation 0.995 / 1.2 1/um)"), r.out());
        assertTrue(r.out().matches("(?s).*out-of-focus light \\d+ % of the light above its floor is not modulated.*"), r.out());
        MainTest.Result chose = reconstruct(thick, "wiener.tif", "--filter", "wiener");
        assertEquals(0, chose.code(), chose.err());
        assertTrue(chose.out().contains("optical sectioning as chosen (Wiener out, no OTF attenuation)"), chose.out());
        MainTest.Result on = reconstruct(thick, "on.tif", "--sectioning", "on");
        assertArrayEquals(read("auto.tif"), read("on.tif"), "auto turned on is on");
        MainTest.Result refused = reconstruct(thick, "x.tif", "--sectioning", "on", "--filter", "rl");
        assertEquals(1, refused.code());
        assertTrue(refused.err().contains("leave out --filter and --attenuation"), refused.err());
    }

    @Test
    void thinDataKeepTodaysResult() throws Exception {
        File thin = stack("thin.tif", SimulationSettings.preset("water60x").size(128).seed(52).build());
        MainTest.Result r = reconstruct(thin, "auto.tif");
        assertEquals(0, r.code(), r.err());
        assertTrue(r.out().contains("optical sectioning off (auto turns it on from"), r.out());
        assertEquals(0, reconstruct(thin, "today.tif", "--filter", "wiener").code());
        assertArrayEquals(read("today.tif"), read("auto.tif"), "the result is today's Wiener out");
    }
}
