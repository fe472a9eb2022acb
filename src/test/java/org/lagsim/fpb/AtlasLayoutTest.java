package org.lagsim.fpb;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.junit.jupiter.api.Test;

import java.util.HashSet;
import java.util.Set;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

class AtlasLayoutTest {

    @ParameterizedTest(name = "{0}x{1}x{2} -> tile {3}x{4}, atlas {5}x{6}, {7} per row, {8} capacity, {9} needed")
    @CsvSource({
        // The worked examples of the format doc, section 1.4.
        "500, 500, 500, 512, 512, 4096, 4096, 8, 64, 63",
        "512, 512, 512, 512, 512, 4096, 4096, 8, 64, 64",
        "256, 256, 100, 256, 256, 1024, 1024, 4, 16, 13",
        "409, 409, 24,  512, 512, 1024, 1024, 2, 4,  3",
        "231, 231, 42,  256, 256, 512,  1024, 2, 8,  6",
        "500, 251, 500, 512, 256, 2048, 4096, 4, 64, 63",
        "150, 101, 37,  256, 128, 512,  512,  2, 8,  5",
        // Tall and narrow: the unpadded-height rule would give 64x256 with no room for a tile row.
        "16,  300, 16,  16,  512, 32,   512,  2, 2,  2",
    })
    void matchesWorkedExamples(int w, int h, int n, int tw, int th, int aw, int ah, int perRow, int capacity, int needed) {
        AtlasLayout l = AtlasLayout.of(w, h, n);
        assertEquals(tw, l.tileWidth(), "tile width");
        assertEquals(th, l.tileHeight(), "tile height");
        assertEquals(aw, l.atlasWidth(), "atlas width");
        assertEquals(ah, l.atlasHeight(), "atlas height");
        assertEquals(perRow, l.tilesPerRow(), "tiles per row");
        assertEquals(capacity, l.tileCapacity(), "capacity");
        assertEquals(needed, l.slicesPerAtlas(), "slices per atlas");
        assertTiles(l);
    }

    @Test
    void placesSlicesRoundRobinWithRowZeroAtTheBottom() {
        AtlasLayout l = AtlasLayout.of(256, 256, 100);
        assertEquals(0, l.atlasOf(0));
        assertEquals(7, l.atlasOf(7));
        assertEquals(0, l.atlasOf(8));
        assertEquals(3, l.atlasOf(99));
        // Slice 0: bottom-left tile of atlas 0.
        assertEquals(0, l.pixelX(0));
        assertEquals(1024 - 256, l.pixelY(0));
        // Slice 8 is the second tile of atlas 0: next column, same bottom row.
        assertEquals(256, l.pixelX(8));
        assertEquals(1024 - 256, l.pixelY(8));
        // Slice 40 = tile 5 of atlas 0: 4 per row, so column 1 of the second row from the bottom.
        assertEquals(1, l.columnOf(40));
        assertEquals(1, l.rowOf(40));
        assertEquals(256, l.pixelX(40));
        assertEquals(1024 - 2 * 256, l.pixelY(40));
        // Last slice, 99 = tile 12 of atlas 3: row 3 (top strip), column 0.
        assertEquals(12, l.tileOf(99));
        assertEquals(0, l.pixelY(99));
    }

    @Test
    void centresSlicesInTheirTile() {
        AtlasLayout l = AtlasLayout.of(150, 101, 37);
        assertEquals(53, l.xOffset());
        assertEquals(13, l.yOffset());
        assertEquals(53, l.pixelX(0));
        assertEquals(512 - 128 + 13, l.pixelY(0));
    }

    @Test
    void everyLayoutHasRoomForAllSlicesWithoutOverlap() {
        int[] sizes = {1, 2, 3, 5, 16, 17, 31, 64, 100, 127, 128, 129, 300, 511, 512};
        for (int w : sizes) {
            for (int h : sizes) {
                for (int n : new int[] {1, 2, 7, 8, 9, 63, 64, 65, 200, 512}) {
                    assertTiles(AtlasLayout.of(w, h, n));
                }
            }
        }
    }

    @Test
    void ceilPowerOfTwo() {
        assertEquals(1, AtlasLayout.ceilPowerOfTwo(1));
        assertEquals(2, AtlasLayout.ceilPowerOfTwo(2));
        assertEquals(4, AtlasLayout.ceilPowerOfTwo(3));
        assertEquals(512, AtlasLayout.ceilPowerOfTwo(409));
        assertEquals(512, AtlasLayout.ceilPowerOfTwo(512));
        assertEquals(1024, AtlasLayout.ceilPowerOfTwo(513));
    }

    @Test
    void refusesEmptyVolumes() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> AtlasLayout.of(10, 0, 5));
        assertTrue(e.getMessage().contains("10 x 0 x 5"), e.getMessage());
    }

    private static void assertTiles(AtlasLayout l) {
        assertTrue(l.tileCapacity() >= l.slicesPerAtlas(), () -> "no room: " + l);
        Set<String> used = new HashSet<>();
        for (int z = 0; z < l.sliceCount(); z++) {
            int x = l.pixelX(z) - l.xOffset();
            int y = l.pixelY(z) - l.yOffset();
            assertTrue(x >= 0 && x + l.tileWidth() <= l.atlasWidth(), () -> "x out of atlas: " + l);
            assertTrue(y >= 0 && y + l.tileHeight() <= l.atlasHeight(), () -> "y out of atlas: " + l);
            assertTrue(used.add(l.atlasOf(z) + ":" + x + ":" + y), () -> "tiles overlap: " + l);
        }
    }
}
