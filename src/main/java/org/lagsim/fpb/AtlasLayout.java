package org.lagsim.fpb;

/**
 * Where each slice of a W x H x N volume goes in the eight FPBioimage texture atlases: power-of-two tiles
 * with the slice centred, ceil(N/8) slices per atlas, atlas i mod 8 at tile floor(i/8), columns left to
 * right and tile row 0 at the bottom of the PNG, as the FPBioimage v4 shader samples it.
 */
public final class AtlasLayout {

    /** The v4 viewer always loads exactly this many atlases. */
    public static final int ATLAS_COUNT = 8;

    private final int sliceWidth;
    private final int sliceHeight;
    private final int sliceCount;
    private final int tileWidth;
    private final int tileHeight;
    private final int atlasWidth;
    private final int atlasHeight;

    private AtlasLayout(int sliceWidth, int sliceHeight, int sliceCount) {
        this.sliceWidth = sliceWidth;
        this.sliceHeight = sliceHeight;
        this.sliceCount = sliceCount;
        this.tileWidth = ceilPowerOfTwo(sliceWidth);
        this.tileHeight = ceilPowerOfTwo(sliceHeight);
        long width = tileWidth;
        long height = ceilPowerOfTwo((long) tileHeight * slicesPerAtlas());
        // The original exporters compare with the unpadded height, which leaves tall narrow stacks without
        // room for one tile row; the padded height keeps at least one row, as the viewer's own packer does.
        while (height > 2 * width && height > tileHeight) {
            height /= 2;
            width *= 2;
        }
        if (width > Integer.MAX_VALUE / 2 || height > Integer.MAX_VALUE / 2 || width * height > Integer.MAX_VALUE) {
            throw new IllegalArgumentException("Atlas of " + width + " x " + height + " pixels for a "
                + sliceWidth + " x " + sliceHeight + " x " + sliceCount + " volume is too large: lower the size limit.");
        }
        this.atlasWidth = (int) width;
        this.atlasHeight = (int) height;
    }

    /** Layout for slices of {@code width} x {@code height} pixels, {@code depth} slices. */
    public static AtlasLayout of(int width, int height, int depth) {
        if (width < 1 || height < 1 || depth < 1) {
            throw new IllegalArgumentException("Volume size must be at least 1 x 1 x 1, got "
                + width + " x " + height + " x " + depth + ".");
        }
        if (width > (1 << 20) || height > (1 << 20)) {
            throw new IllegalArgumentException("Slices of " + width + " x " + height + " are too large for an atlas.");
        }
        return new AtlasLayout(width, height, depth);
    }

    /** Smallest power of two that is at least {@code v} (v >= 1). */
    public static int ceilPowerOfTwo(int v) {
        return (int) ceilPowerOfTwo((long) v);
    }

    private static long ceilPowerOfTwo(long v) {
        long p = 1;
        while (p < v) {
            p <<= 1;
        }
        return p;
    }

    public int sliceWidth() { return sliceWidth; }
    public int sliceHeight() { return sliceHeight; }
    public int sliceCount() { return sliceCount; }
    public int tileWidth() { return tileWidth; }
    public int tileHeight() { return tileHeight; }
    public int atlasWidth() { return atlasWidth; }
    public int atlasHeight() { return atlasHeight; }

    public int xOffset() { return (tileWidth - sliceWidth) / 2; }
    public int yOffset() { return (tileHeight - sliceHeight) / 2; }

    public int slicesPerAtlas() { return (sliceCount + ATLAS_COUNT - 1) / ATLAS_COUNT; }
    public int tilesPerRow() { return atlasWidth / tileWidth; }
    public int tileRows() { return atlasHeight / tileHeight; }
    /** Tiles one atlas has room for; at least {@link #slicesPerAtlas()}. */
    public int tileCapacity() { return tilesPerRow() * tileRows(); }

    public int atlasOf(int slice) { return checked(slice) % ATLAS_COUNT; }
    public int tileOf(int slice) { return checked(slice) / ATLAS_COUNT; }
    public int columnOf(int slice) { return tileOf(slice) % tilesPerRow(); }
    /** Tile row counted from the bottom of the PNG. */
    public int rowOf(int slice) { return tileOf(slice) / tilesPerRow(); }

    /** PNG x (left origin) of the slice's first pixel column. */
    public int pixelX(int slice) { return columnOf(slice) * tileWidth + xOffset(); }
    /** PNG y (top origin) of the slice's top row: tile rows stack upwards from the bottom edge. */
    public int pixelY(int slice) { return atlasHeight - (rowOf(slice) + 1) * tileHeight + yOffset(); }

    private int checked(int slice) {
        if (slice < 0 || slice >= sliceCount) {
            throw new IndexOutOfBoundsException("Slice " + slice + " is outside 0.." + (sliceCount - 1) + ".");
        }
        return slice;
    }

    @Override
    public String toString() {
        return "AtlasLayout[" + sliceWidth + "x" + sliceHeight + "x" + sliceCount + ", tile " + tileWidth + "x" + tileHeight
            + ", atlas " + atlasWidth + "x" + atlasHeight + ", " + tilesPerRow() + " per row, "
            + slicesPerAtlas() + "/" + tileCapacity() + " tiles used]";
    }
}
