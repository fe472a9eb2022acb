package org.lagsim.fpb;

import com.google.gson.JsonElement;
import com.google.gson.JsonObject;
import com.google.gson.JsonPrimitive;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Random;
import java.util.stream.Stream;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

class FpbExporterTest {

    @TempDir
    Path dir;

    private FpbSettings.Builder settings(String name) {
        return FpbSettings.builder().name(name).outputFolder(dir.toString());
    }

    static RgbVolume randomVolume(int w, int h, int n, long seed, boolean alpha) {
        Random r = new Random(seed);
        int[][] s = new int[n][w * h];
        for (int[] slice : s) {
            for (int i = 0; i < slice.length; i++) {
                slice[i] = alpha ? r.nextInt() : 0xff000000 | r.nextInt(0x1000000);
            }
        }
        return new RgbVolume(w, h, s);
    }

    @Test
    void roundTripRestoresEveryVoxelOfAnOddSizedVolume() throws IOException {
        RgbVolume in = randomVolume(37, 21, 11, 1, false);
        FpbExporter.Result r = FpbExporter.export(in, new double[] {0.1, 0.1, 0.3}, settings("odd").build());
        RgbVolume out = ExportReader.volume(r.folder());
        assertEquals(37, out.width());
        assertEquals(21, out.height());
        assertEquals(11, out.depth());
        for (int z = 0; z < 11; z++) {
            assertArrayEquals(in.slice(z), out.slice(z), "slice " + z);
        }
    }

    @Test
    void roundTripKeepsAlpha() throws IOException {
        RgbVolume in = randomVolume(16, 16, 9, 2, true);
        FpbExporter.Result r = FpbExporter.export(in, new double[] {1, 1, 1}, settings("alpha").alpha(true).build());
        RgbVolume out = ExportReader.volume(r.folder());
        for (int z = 0; z < 9; z++) {
            assertArrayEquals(in.slice(z), out.slice(z), "slice " + z);
        }
    }

    @Test
    void paddingAroundTheDataIsBlack() throws IOException {
        RgbVolume in = randomVolume(5, 3, 2, 3, false);
        FpbExporter.Result r = FpbExporter.export(in, new double[] {1, 1, 1}, settings("pad").build());
        JsonObject j = ExportReader.json(r.folder());
        AtlasLayout l = AtlasLayout.of(8, 4, 2);
        RgbVolume padded = AtlasPacker.unpack(readAtlases(r.folder(), j), l);
        assertEquals(0xff000000, padded.get(0, 0, 0));
        assertEquals(0xff000000, padded.get(7, 3, 1));
        assertEquals(in.get(0, 0, 0), padded.get(1, 0, 0));
    }

    private static int[][] readAtlases(Path folder, JsonObject j) throws IOException {
        int[][] a = new int[8][];
        for (int i = 0; i < 8; i++) {
            java.awt.image.BufferedImage img = javax.imageio.ImageIO.read(
                folder.resolve(FpbJsonInfo.atlasFileName(j.get("uniqueName").getAsString(), i)).toFile());
            a[i] = img.getRGB(0, 0, img.getWidth(), img.getHeight(), null, 0, img.getWidth());
        }
        return a;
    }

    @Test
    void jsonHasEveryV4FieldWithTheRightType() throws IOException {
        RgbVolume in = randomVolume(150, 101, 37, 4, false);
        FpbExporter.Result r = FpbExporter.export(in, new double[] {0.2, 0.2, 0.5}, settings("types").build());
        JsonObject j = ExportReader.json(r.folder());
        assertString(j, "uniqueName", "types");
        assertString(j, "imagePrefix", "types_z");
        assertString(j, "numberingFormat", "0000");
        assertString(j, "fileType", "png");
        assertString(j, "pathToImages", "./");
        assertString(j, "atlasMode", "true");
        assertString(j, "imageAlpha", "false");
        assertString(j, "pathToFPBioimage", FpbSettings.DEFAULT_FPBIOIMAGE_ADDRESS);
        assertInteger(j, "numberOfImages", 37);
        // Pre-padded: the declared slice size is the power-of-two tile, so v4 stretches no padding.
        assertInteger(j, "sliceWidth", 256);
        assertInteger(j, "sliceHeight", 128);
        assertInteger(j, "contentWidth", 150);
        assertInteger(j, "contentHeight", 101);
        assertInteger(j, "projection", 1);
        assertNumber(j, "opacity", 5.0);
        assertNumber(j, "intensity", 1.5);
        assertNumber(j, "threshold", 0.05);
        JsonObject v = j.getAsJsonObject("voxelSize");
        assertNumber(v, "x", 0.2);
        assertNumber(v, "y", 0.2);
        assertNumber(v, "z", 0.5);
        for (int a = 0; a < 8; a++) {
            assertTrue(Files.isRegularFile(r.folder().resolve("types_z000" + a + ".png")), "atlas " + a);
        }
        assertTrue(Files.isRegularFile(r.folder().resolve("fpb-viewer.js")));
    }

    @Test
    void alphaExportAsksForTheAlphaComposite() throws IOException {
        FpbExporter.Result r = FpbExporter.export(randomVolume(8, 8, 4, 5, true), new double[] {1, 1, 1},
            settings("rgba").alpha(true).build());
        JsonObject j = ExportReader.json(r.folder());
        assertString(j, "imageAlpha", "true");
        assertInteger(j, "projection", 2);
    }

    @Test
    void bundledPageDefinesTheConfigurationInline() throws IOException {
        FpbExporter.Result r = FpbExporter.export(randomVolume(8, 8, 4, 6, false), new double[] {1, 1, 1},
            settings("page").build());
        String html = new String(Files.readAllBytes(r.indexPage()), StandardCharsets.UTF_8);
        assertTrue(html.contains("var fpb = {"), html);
        assertTrue(html.indexOf("var fpb") < html.indexOf("src=\"fpb-viewer.js\""), html);
        assertFalse(java.util.regex.Pattern.compile("(src|href)=\"(https?:)?//").matcher(html).find(),
            "the bundled page must load nothing from another host");
    }

    @Test
    void fpbioimagePageDefinesFpbBeforeTheLoader() throws IOException {
        FpbExporter.Result r = FpbExporter.export(randomVolume(8, 8, 4, 7, false), new double[] {1, 1, 1},
            settings("v4").viewer(ViewerChoice.FPBIOIMAGE).fpbioimageAddress("https://example.org/fpb/4/").build());
        String html = new String(Files.readAllBytes(r.indexPage()), StandardCharsets.UTF_8);
        int config = html.indexOf("var fpb = {");
        int loader = html.indexOf("<script src=\"https://example.org/fpb/4/FPProgress.js\">");
        assertTrue(config > 0 && loader > config, html);
        assertTrue(html.indexOf("<div id=\"fpbDiv\">") < loader, html);
        assertString(ExportReader.json(r.folder()), "pathToFPBioimage", "https://example.org/fpb/4");
        assertFalse(Files.exists(r.folder().resolve("fpb-viewer.js")));
    }

    @Test
    void httpViewerAddressIsRefused() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () ->
            settings("x").viewer(ViewerChoice.FPBIOIMAGE).fpbioimageAddress("http://fpb.ceb.cam.ac.uk/4").build());
        assertTrue(e.getMessage().contains("https://"), e.getMessage());
    }

    @Test
    void invalidNameIsCorrectedAndTheCorrectedNameIsUsed() throws IOException {
        FpbExporter.Result r = FpbExporter.export(randomVolume(8, 8, 4, 8, false), new double[] {1, 1, 1},
            settings("my cells (day 2).tif").build());
        assertEquals(dir.resolve("my_cells_day_2_tif"), r.folder());
        assertTrue(Files.isRegularFile(r.folder().resolve("my_cells_day_2_tif_z0000.png")));
        assertString(ExportReader.json(r.folder()), "uniqueName", "my_cells_day_2_tif");
        assertTrue(r.notes().get(0).contains("my_cells_day_2_tif"), r.notes().toString());
    }

    @Test
    void existingFolderIsNeverSilentlyOverwritten() throws IOException {
        Path existing = Files.createDirectories(dir.resolve("taken"));
        Files.write(existing.resolve("notes.txt"), new byte[] {1});
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () ->
            FpbExporter.export(randomVolume(8, 8, 4, 9, false), new double[] {1, 1, 1}, settings("taken").build()));
        assertTrue(e.getMessage().contains("already exists") && e.getMessage().contains("another name"), e.getMessage());
        // Overwrite is only for earlier exports: a folder without jsonInfo.json stays untouched.
        assertThrows(IllegalArgumentException.class, () -> FpbExporter.export(randomVolume(8, 8, 4, 9, false),
            new double[] {1, 1, 1}, settings("taken").overwrite(true).build()));
        assertTrue(Files.exists(existing.resolve("notes.txt")));
        assertNoPartialFolders();
    }

    @Test
    void overwriteReplacesAnEarlierExport() throws IOException {
        FpbExporter.export(randomVolume(8, 8, 4, 10, false), new double[] {1, 1, 1}, settings("again").build());
        RgbVolume second = randomVolume(8, 8, 6, 11, false);
        FpbExporter.Result r = FpbExporter.export(second, new double[] {1, 1, 1}, settings("again").overwrite(true).build());
        assertEquals(6, ExportReader.json(r.folder()).get("numberOfImages").getAsInt());
        assertArrayEquals(second.slice(5), ExportReader.volume(r.folder()).slice(5));
        assertNoPartialFolders();
    }

    @Test
    void singlePlaneIsRefused() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () ->
            FpbExporter.export(randomVolume(8, 8, 1, 12, false), new double[] {1, 1, 1}, settings("flat").build()));
        assertTrue(e.getMessage().contains("single 2D plane"), e.getMessage());
        assertFalse(Files.exists(dir.resolve("flat")));
    }

    @Test
    void fitToLimitKeepsTheSliceShape() {
        assertArrayEquals(new int[] {512, 256, 512}, FpbExporter.fitToLimit(1024, 512, 700, 512));
        assertArrayEquals(new int[] {100, 80, 30}, FpbExporter.fitToLimit(100, 80, 30, 512));
        assertArrayEquals(new int[] {171, 512, 512}, FpbExporter.fitToLimit(400, 1200, 512, 512));
    }

    @Test
    void depthResamplingKeepsTheEndSlices() {
        RgbVolume in = randomVolume(4, 4, 9, 13, false);
        RgbVolume out = in.resampleDepth(5);
        assertEquals(5, out.depth());
        // 9 -> 5 samples slice centres at 0.4, 2.2, 4, 5.8, 7.6: the middle one is an original slice.
        assertArrayEquals(in.slice(4), out.slice(2));
    }

    private void assertNoPartialFolders() throws IOException {
        try (Stream<Path> s = Files.list(dir)) {
            assertTrue(s.noneMatch(p -> p.getFileName().toString().contains(".partial-")), "a temporary folder was left");
        }
    }

    private static void assertString(JsonObject j, String field, String expected) {
        JsonElement e = j.get(field);
        assertTrue(e != null && e.isJsonPrimitive() && ((JsonPrimitive) e).isString(), field + " must be a string: " + e);
        assertEquals(expected, e.getAsString(), field);
    }

    private static void assertInteger(JsonObject j, String field, int expected) {
        JsonElement e = j.get(field);
        assertTrue(e != null && e.isJsonPrimitive() && ((JsonPrimitive) e).isNumber(), field + " must be a number: " + e);
        assertFalse(e.getAsString().contains("."), field + " must be an integer: " + e);
        assertEquals(expected, e.getAsInt(), field);
    }

    private static void assertNumber(JsonObject j, String field, double expected) {
        JsonElement e = j.get(field);
        assertTrue(e != null && e.isJsonPrimitive() && ((JsonPrimitive) e).isNumber(), field + " must be a number: " + e);
        assertEquals(expected, e.getAsDouble(), 1e-12, field);
    }
}
