package org.lagsim.fpb;

/**
 * Packs a volume into the eight atlases of an {@link AtlasLayout} and unpacks atlases back into a volume;
 * the inverse lets tests and users check that an export holds exactly the data that went in.
 */
public final class AtlasPacker {

    private AtlasPacker() {
    }

    /** The eight atlases (packed ARGB, top row first); unused tiles and padding are 0. */
    public static int[][] pack(RgbVolume volume, AtlasLayout layout) {
        requireMatch(volume.width(), volume.height(), volume.depth(), layout);
        int aw = layout.atlasWidth();
        int[][] atlases = new int[AtlasLayout.ATLAS_COUNT][aw * layout.atlasHeight()];
        int w = layout.sliceWidth();
        for (int z = 0; z < volume.depth(); z++) {
            int[] dst = atlases[layout.atlasOf(z)];
            int[] src = volume.slice(z);
            int x0 = layout.pixelX(z);
            int y0 = layout.pixelY(z);
            for (int y = 0; y < layout.sliceHeight(); y++) {
                System.arraycopy(src, y * w, dst, (y0 + y) * aw + x0, w);
            }
        }
        return atlases;
    }

    /** Reads every slice of {@code layout} back out of the eight atlases. */
    public static RgbVolume unpack(int[][] atlases, AtlasLayout layout) {
        if (atlases.length != AtlasLayout.ATLAS_COUNT) {
            throw new IllegalArgumentException("Expected " + AtlasLayout.ATLAS_COUNT + " atlases, got " + atlases.length + ".");
        }
        int aw = layout.atlasWidth();
        for (int a = 0; a < atlases.length; a++) {
            if (atlases[a].length != aw * layout.atlasHeight()) {
                throw new IllegalArgumentException("Atlas " + a + " is not " + aw + " x " + layout.atlasHeight() + " pixels.");
            }
        }
        int w = layout.sliceWidth();
        int[][] slices = new int[layout.sliceCount()][w * layout.sliceHeight()];
        for (int z = 0; z < slices.length; z++) {
            int[] src = atlases[layout.atlasOf(z)];
            int x0 = layout.pixelX(z);
            int y0 = layout.pixelY(z);
            for (int y = 0; y < layout.sliceHeight(); y++) {
                System.arraycopy(src, (y0 + y) * aw + x0, slices[z], y * w, w);
            }
        }
        return new RgbVolume(w, layout.sliceHeight(), slices);
    }

    private static void requireMatch(int w, int h, int n, AtlasLayout layout) {
        if (w != layout.sliceWidth() || h != layout.sliceHeight() || n != layout.sliceCount()) {
            throw new IllegalArgumentException("Volume " + w + " x " + h + " x " + n + " does not match " + layout + ".");
        }
    }
}
