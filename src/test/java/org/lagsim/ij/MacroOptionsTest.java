package org.lagsim.ij;

import org.junit.jupiter.api.Test;

import java.util.Arrays;
import java.util.HashSet;

import static org.junit.jupiter.api.Assertions.*;

class MacroOptionsTest {
    @Test
    void keysValuesBracketsAndBareCheckboxes() {
        MacroOptions m = new MacroOptions("lens=[100X oil TIRF] wiener=0.05 otf_attenuation input=[/data/my raw] emission=525,600 ");
        assertEquals(Arrays.asList("lens", "wiener", "otf_attenuation", "input", "emission"), new java.util.ArrayList<>(m.keys()));
        assertEquals("100X oil TIRF", m.value("lens"));
        assertEquals("0.05", m.value("wiener"));
        assertEquals("/data/my raw", m.value("input"));
        assertEquals("525,600", m.value("emission"));
        assertEquals("", m.value("otf_attenuation"));
        assertNull(m.value("batch"));
    }

    @Test
    void aKeyThatIsOnlyTheEndOfAnotherIsNotFound() {
        MacroOptions m = new MacroOptions("attenuation_strength=0.9");
        assertFalse(m.has("strength"));
        assertNull(m.value("strength"));
    }

    @Test
    void unknownKeysAreNamedWithTheAcceptedOnes() {
        MacroOptions m = new MacroOptions("wienr=0.2 lens=Custom");
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> m.checkKnown("LAG SIM dialog", new HashSet<>(Arrays.asList("lens", "wiener"))));
        assertTrue(e.getMessage().contains("[wienr]") && e.getMessage().contains("wiener"), e.getMessage());
    }

    @Test
    void labelKeysFollowImageJ() {
        assertEquals("wiener", MacroOptions.keyOf("Wiener parameter"));
        assertEquals("apodisation_cutoff", MacroOptions.keyOf("Apodisation_cutoff"));
        assertEquals("na", MacroOptions.keyOf("NA (Custom lens only)"));
    }
}
