package org.lagsim.fpb;

import com.google.gson.JsonObject;
import com.google.gson.JsonParser;

import javax.imageio.ImageIO;
import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;

/** Reads an exported folder back the way a viewer does: jsonInfo.json, then the eight PNGs (via ImageIO). */
public final class ExportReader {

    private ExportReader() {
    }

    public static JsonObject json(Path folder) throws IOException {
        return JsonParser.parseString(new String(Files.readAllBytes(folder.resolve("jsonInfo.json")), StandardCharsets.UTF_8))
            .getAsJsonObject();
    }

    /** The unpadded volume, decoded independently of the exporter's PNG encoder. */
    public static RgbVolume volume(Path folder) throws IOException {
        JsonObject j = json(folder);
        AtlasLayout layout = AtlasLayout.of(j.get("sliceWidth").getAsInt(), j.get("sliceHeight").getAsInt(),
            j.get("numberOfImages").getAsInt());
        int[][] atlases = new int[8][];
        for (int a = 0; a < 8; a++) {
            String file = j.get("imagePrefix").getAsString() + String.format("%04d", a) + ".png";
            BufferedImage img = ImageIO.read(folder.resolve(file).toFile());
            if (img.getWidth() != layout.atlasWidth() || img.getHeight() != layout.atlasHeight()) {
                throw new AssertionError(file + " is " + img.getWidth() + "x" + img.getHeight() + ", layout says " + layout);
            }
            atlases[a] = img.getRGB(0, 0, img.getWidth(), img.getHeight(), null, 0, img.getWidth());
        }
        RgbVolume padded = AtlasPacker.unpack(atlases, layout);
        int cw = j.get("contentWidth").getAsInt();
        int ch = j.get("contentHeight").getAsInt();
        return padded.crop((layout.sliceWidth() - cw) / 2, (layout.sliceHeight() - ch) / 2, cw, ch);
    }
}
