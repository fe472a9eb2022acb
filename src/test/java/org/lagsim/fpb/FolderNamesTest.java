package org.lagsim.fpb;

import org.junit.jupiter.api.Test;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

class FolderNamesTest {

    @Test
    void keepsValidNames() {
        assertEquals("cells-day_2", FolderNames.correct("cells-day_2"));
        assertTrue(FolderNames.isValid("abc"));
    }

    @Test
    void replacesRunsOfUnsafeCharactersWithOneUnderscore() {
        assertEquals("a_b_c", FolderNames.correct("a b/c"));
        assertEquals("x_y", FolderNames.correct("x !@#£$%&*()+=|<>?{}[]~., y"));
        assertEquals("name", FolderNames.correct("  name.  "));
        assertFalse(FolderNames.isValid("a.b"));
    }

    @Test
    void neverReturnsAnEmptyOrReservedName() {
        assertEquals("volume", FolderNames.correct("..."));
        assertEquals("volume", FolderNames.correct(null));
        assertEquals("CON_volume", FolderNames.correct("CON"));
        assertEquals(64, FolderNames.correct("x".repeat(100)).length());
    }
}
