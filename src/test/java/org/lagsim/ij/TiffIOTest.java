package org.lagsim.ij;

import ij.ImagePlus;
import ij.io.FileSaver;
import ij.process.ColorProcessor;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.File;
import java.nio.file.Files;
import java.nio.file.Path;

import static org.junit.jupiter.api.Assertions.*;

class TiffIOTest {

    private static float[][] planes(int n, int w, int h) {
        float[][] p = new float[n][w * h];
        for (int k = 0; k < n; k++) for (int i = 0; i < w * h; i++) p[k][i] = k * 1000 + i % 977 + 0.25f;
        return p;
    }

    @Test
    void floatStackRoundTripsWithCalibrationInMicrons(@TempDir Path dir) throws Exception {
        File f = dir.resolve("out.tif").toFile();
        float[][] p = planes(9, 70, 50);
        TiffIO.writeFloat(f, p, 70, 50, 32.5);
        ImagePlus imp = new ij.io.Opener().openImage(f.getPath());
        assertEquals("micron", imp.getCalibration().getUnit());
        assertEquals(0.0325, imp.getCalibration().pixelWidth, 1e-9);
        assertEquals(0.0325, imp.getCalibration().pixelHeight, 1e-9);
        TiffIO.Image back = TiffIO.read(f);
        assertEquals(9, back.nPlanes());
        assertEquals(70, back.width());
        assertEquals(50, back.height());
        assertEquals(32.5, back.pixelNm(), 1e-6);
        for (int k = 0; k < 9; k++) assertArrayEquals(p[k], back.planes()[k]);
        try (var s = Files.list(dir)) {
            assertEquals(1, s.count(), "no temporary file left behind");
        }
    }

    @Test
    void uint16StackReadsBackAsRoundedValues(@TempDir Path dir) throws Exception {
        File f = dir.resolve("raw.tif").toFile();
        float[][] p = planes(2, 64, 64);
        p[0][0] = 70000;
        TiffIO.writeUint16(f, p, 64, 64, 65);
        TiffIO.Image back = TiffIO.read(f);
        assertEquals(16, back.bitDepth());
        assertEquals(65535, back.planes()[0][0]);
        assertEquals(Math.rint(p[1][5]), back.planes()[1][5]);
        assertEquals(65, back.pixelNm(), 1e-4);
    }

    @Test
    void rgbImagesAreRefusedWithAHint(@TempDir Path dir) throws Exception {
        File f = dir.resolve("rgb.tif").toFile();
        new FileSaver(new ImagePlus("rgb", new ColorProcessor(64, 64))).saveAsTiff(f.getPath());
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> TiffIO.read(f));
        assertTrue(e.getMessage().contains("RGB images are not raw SIM data: open the original camera TIFF"), e.getMessage());
    }

    @Test
    void writingOverTheInputIsRefusedAndLeavesItIntact(@TempDir Path dir) throws Exception {
        File in = dir.resolve("in.tif").toFile();
        TiffIO.writeFloat(in, planes(1, 64, 64), 64, 64, 65);
        byte[] before = Files.readAllBytes(in.toPath());
        File same = new File(dir.toFile(), "./sub/../in.tif");
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> TiffIO.writeFloat(same, planes(1, 64, 64), 64, 64, 65, in));
        assertTrue(e.getMessage().contains("is the input file"), e.getMessage());
        assertArrayEquals(before, Files.readAllBytes(in.toPath()));
    }

    @Test
    void missingFileGivesAClearError(@TempDir Path dir) {
        Exception e = assertThrows(java.io.IOException.class, () -> TiffIO.read(dir.resolve("none.tif").toFile()));
        assertTrue(e.getMessage().contains("does not exist"));
    }
}
