package org.lagsim.plugins;

import ij.CompositeImage;
import ij.ImagePlus;
import ij.ImageStack;
import ij.process.ByteProcessor;
import ij.process.ColorProcessor;
import ij.process.LUT;
import ij.process.ShortProcessor;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.lagsim.fpb.ExportReader;
import org.lagsim.fpb.FpbExporter;
import org.lagsim.fpb.FpbSettings;
import org.lagsim.fpb.Projection;
import org.lagsim.fpb.RgbVolume;
import org.lagsim.fpb.ViewerChoice;

import java.awt.Color;
import java.io.IOException;
import java.nio.file.Path;
import java.util.Random;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

class FpbHelperPluginTest {

    private static final int W = 37;
    private static final int H = 21;
    private static final int N = 11;

    @TempDir
    Path dir;

    private FpbSettings settings(String name) {
        return FpbSettings.builder().name(name).outputFolder(dir.toString()).build();
    }

    private static ImagePlus image(String title, ImageStack stack, int c, int z, int t) {
        ImagePlus imp = new ImagePlus(title, stack);
        imp.setDimensions(c, z, t);
        imp.getCalibration().pixelWidth = 0.1;
        imp.getCalibration().pixelHeight = 0.1;
        imp.getCalibration().pixelDepth = 0.25;
        return imp;
    }

    private static int gray(int v) {
        return 0xff000000 | v << 16 | v << 8 | v;
    }

    @Test
    void eightBitRoundTripsThroughTheAtlases() throws IOException {
        Random r = new Random(1);
        ImageStack s = new ImageStack(W, H);
        byte[][] planes = new byte[N][W * H];
        for (byte[] p : planes) {
            r.nextBytes(p);
            s.addSlice(new ByteProcessor(W, H, p));
        }
        ImagePlus imp = image("gray8", s, 1, N, 1);
        imp.setDisplayRange(0, 255);
        RgbVolume out = ExportReader.volume(FpbHelperPlugin.export(imp, settings("gray8")).folder());
        assertEquals(N, out.depth());
        for (int z : new int[] {0, 1, N / 2, N - 1}) {
            for (int i = 0; i < W * H; i++) {
                assertEquals(gray(planes[z][i] & 0xff), out.slice(z)[i], "slice " + z + " pixel " + i);
            }
        }
    }

    @Test
    void sixteenBitUsesTheDisplayRange() throws IOException {
        Random r = new Random(2);
        ImageStack s = new ImageStack(W, H);
        int[][] expected = new int[N][W * H];
        for (int z = 0; z < N; z++) {
            short[] p = new short[W * H];
            for (int i = 0; i < p.length; i++) {
                int k = r.nextInt(256);
                p[i] = (short) (k * 256 + 64);
                expected[z][i] = gray(k);
            }
            s.addSlice(new ShortProcessor(W, H, p, null));
        }
        ImagePlus imp = image("gray16", s, 1, N, 1);
        imp.setDisplayRange(0, 65535);
        RgbVolume out = ExportReader.volume(FpbHelperPlugin.export(imp, settings("gray16")).folder());
        for (int z = 0; z < N; z++) {
            for (int i = 0; i < W * H; i++) {
                assertEquals(expected[z][i], out.slice(z)[i], "slice " + z + " pixel " + i);
            }
        }
    }

    @Test
    void rgbRoundTripsExactly() throws IOException {
        Random r = new Random(3);
        ImageStack s = new ImageStack(W, H);
        int[][] planes = new int[N][W * H];
        for (int z = 0; z < N; z++) {
            for (int i = 0; i < W * H; i++) {
                planes[z][i] = r.nextInt(0x1000000);
            }
            s.addSlice(new ColorProcessor(W, H, planes[z].clone()));
        }
        ImagePlus imp = image("rgb", s, 1, N, 1);
        RgbVolume out = ExportReader.volume(FpbHelperPlugin.export(imp, settings("rgb")).folder());
        for (int z = 0; z < N; z++) {
            for (int i = 0; i < W * H; i++) {
                assertEquals(0xff000000 | planes[z][i], out.slice(z)[i], "slice " + z + " pixel " + i);
            }
        }
    }

    @Test
    void twoChannelCompositeSumsChannelColours() throws IOException {
        Random r = new Random(4);
        ImageStack s = new ImageStack(W, H);
        byte[][] red = new byte[N][W * H];
        byte[][] green = new byte[N][W * H];
        for (int z = 0; z < N; z++) {
            r.nextBytes(red[z]);
            r.nextBytes(green[z]);
            // Hyperstack order: channels fastest.
            s.addSlice(new ByteProcessor(W, H, red[z]));
            s.addSlice(new ByteProcessor(W, H, green[z]));
        }
        CompositeImage ci = new CompositeImage(image("two", s, 2, N, 1), CompositeImage.COMPOSITE);
        ci.setChannelLut(LUT.createLutFromColor(Color.red), 1);
        ci.setChannelLut(LUT.createLutFromColor(Color.green), 2);
        for (int c = 1; c <= 2; c++) {
            ci.setC(c);
            ci.setDisplayRange(0, 255);
        }
        RgbVolume out = ExportReader.volume(FpbHelperPlugin.export(ci, settings("two")).folder());
        assertEquals(N, out.depth());
        for (int z : new int[] {0, N / 2, N - 1}) {
            for (int i = 0; i < W * H; i++) {
                int expected = 0xff000000 | (red[z][i] & 0xff) << 16 | (green[z][i] & 0xff) << 8;
                assertEquals(expected, out.slice(z)[i], "slice " + z + " pixel " + i);
            }
        }
    }

    @Test
    void hyperstackExportsTheChosenTimePoint() throws IOException {
        ImageStack s = new ImageStack(8, 8);
        for (int t = 1; t <= 2; t++) {
            for (int z = 1; z <= 3; z++) {
                byte[] p = new byte[64];
                java.util.Arrays.fill(p, (byte) (t * 100 + z));
                s.addSlice(new ByteProcessor(8, 8, p));
            }
        }
        ImagePlus imp = image("timed", s, 1, 3, 2);
        imp.setDisplayRange(0, 255);
        FpbExporter.Result res = FpbHelperPlugin.export(imp, settings("timed").toBuilder().timePoint(2).build());
        RgbVolume out = ExportReader.volume(res.folder());
        assertEquals(3, out.depth());
        for (int z = 0; z < 3; z++) {
            assertEquals(gray(200 + z + 1), out.get(4, 4, z), "slice " + z);
        }
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () ->
            FpbHelperPlugin.export(imp, settings("late").toBuilder().timePoint(3).build()));
        assertTrue(e.getMessage().contains("has 2 time points"), e.getMessage());
    }

    @Test
    void largeStacksAreResampledAndKeepTheirPhysicalShape() throws IOException {
        ImageStack s = new ImageStack(600, 300);
        for (int z = 0; z < 300; z++) {
            s.addSlice(new ByteProcessor(600, 300));
        }
        ImagePlus imp = image("big", s, 1, 300, 1);
        FpbExporter.Result r = FpbHelperPlugin.export(imp, settings("big").toBuilder().sizeLimit(256).build());
        com.google.gson.JsonObject j = ExportReader.json(r.folder());
        assertEquals(256, j.get("contentWidth").getAsInt());
        assertEquals(128, j.get("contentHeight").getAsInt());
        assertEquals(256, j.get("numberOfImages").getAsInt());
        com.google.gson.JsonObject v = j.getAsJsonObject("voxelSize");
        // Physical size is unchanged: 600 x 0.1, 300 x 0.1, 300 x 0.25.
        assertEquals(60.0, 256 * v.get("x").getAsDouble(), 1e-9);
        assertEquals(30.0, 128 * v.get("y").getAsDouble(), 1e-9);
        assertEquals(75.0, 256 * v.get("z").getAsDouble(), 1e-9);
    }

    @Test
    void singlePlaneImageIsRefused() {
        ImagePlus imp = new ImagePlus("flat", new ByteProcessor(16, 16));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
            () -> FpbHelperPlugin.export(imp, settings("flat")));
        assertTrue(e.getMessage().contains("single Z plane"), e.getMessage());
    }

    @Test
    void macroOptionsGiveTheSameSettingsAsTheBuilder() {
        ImageStack s = new ImageStack(8, 8);
        for (int i = 0; i < 6; i++) {
            s.addSlice(new ByteProcessor(8, 8));
        }
        ImagePlus imp = image("opts", s, 1, 3, 2);
        FpbSettings fromMacro = FpbHelperPlugin.settingsFromMacro("name=[my cells] output=[" + dir + "] size=256 time=2 "
            + "alpha projection=[Maximum intensity] opacity=3.5 intensity=1.2 cutoff=0.1 viewer=fpbioimage "
            + "address=https://example.org/fpb/4 overwrite", imp);
        FpbSettings expected = FpbSettings.builder().name("my cells").outputFolder(dir.toString()).sizeLimit(256)
            .timePoint(2).alpha(true).projection(Projection.MAXIMUM).opacity(3.5).intensity(1.2).cutoff(0.1)
            .viewer(ViewerChoice.FPBIOIMAGE).fpbioimageAddress("https://example.org/fpb/4").overwrite(true).build();
        assertEquals(expected, fromMacro);
        assertEquals("my_cells", fromMacro.folderName());

        FpbSettings minimal = FpbHelperPlugin.settingsFromMacro("name=opts output=" + dir, imp);
        assertEquals(FpbSettings.builder().name("opts").outputFolder(dir.toString()).build(), minimal);
        assertEquals(Projection.ALPHA, FpbHelperPlugin.settingsFromMacro("output=" + dir + " projection=alpha", imp).projection());
    }

    @Test
    void unknownMacroKeysAreReported() {
        ImagePlus imp = new ImagePlus("x", new ByteProcessor(8, 8));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
            () -> FpbHelperPlugin.settingsFromMacro("name=a output=" + dir + " opacty=2", imp));
        assertTrue(e.getMessage().contains("opacty") && e.getMessage().contains("opacity"), e.getMessage());
    }
}
