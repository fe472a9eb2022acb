package org.lagsim.fpb;

import com.google.gson.Gson;
import com.google.gson.GsonBuilder;
import com.google.gson.JsonObject;

/**
 * Builds the {@code jsonInfo.json} object with every field the FPBioimage v4 viewer reads, in the types
 * Unity's JsonUtility insists on (booleans as the strings "true"/"false", sizes as integers), plus
 * {@code contentWidth}/{@code contentHeight}, which v4 ignores and the bundled viewer uses to crop the padding.
 */
public final class FpbJsonInfo {

    public static final String NUMBERING_FORMAT = "0000";
    private static final Gson GSON = new GsonBuilder().setPrettyPrinting().create();

    private FpbJsonInfo() {
    }

    /** File name of atlas {@code index} for the given folder name, as the viewer requests it. */
    public static String atlasFileName(String folderName, int index) {
        return imagePrefix(folderName) + String.format("%04d", index) + ".png";
    }

    static String imagePrefix(String folderName) {
        return folderName + "_z";
    }

    /**
     * @param layout layout of the padded slices actually written
     * @param contentWidth width of the data inside each padded slice (it is centred)
     * @param voxelSize x, y, z size of one voxel of the written volume; only the ratio matters
     */
    public static JsonObject build(String folderName, AtlasLayout layout, int contentWidth, int contentHeight,
                                   double[] voxelSize, FpbSettings s) {
        JsonObject o = new JsonObject();
        o.addProperty("uniqueName", folderName);
        o.addProperty("numberOfImages", layout.sliceCount());
        o.addProperty("sliceWidth", layout.sliceWidth());
        o.addProperty("sliceHeight", layout.sliceHeight());
        o.addProperty("contentWidth", contentWidth);
        o.addProperty("contentHeight", contentHeight);
        o.addProperty("imagePrefix", imagePrefix(folderName));
        o.addProperty("numberingFormat", NUMBERING_FORMAT);
        o.addProperty("fileType", "png");
        o.addProperty("pathToImages", "./");
        o.addProperty("atlasMode", "true");
        o.addProperty("imageAlpha", s.alpha() ? "true" : "false");
        JsonObject v = new JsonObject();
        v.addProperty("x", voxelSize[0]);
        v.addProperty("y", voxelSize[1]);
        v.addProperty("z", voxelSize[2]);
        o.add("voxelSize", v);
        o.addProperty("opacity", s.opacity());
        o.addProperty("intensity", s.intensity());
        o.addProperty("threshold", s.cutoff());
        o.addProperty("projection", s.projection().v4Index(s.alpha()));
        o.addProperty("pathToFPBioimage", s.fpbioimageAddress());
        return o;
    }

    public static String toJson(JsonObject o) {
        return GSON.toJson(o);
    }
}
