package org.lagsim.fpb;

import java.util.Locale;

/** Label matching shared by the choice enums. */
final class Choices {

    private Choices() {
    }

    static boolean matches(String text, String label) {
        if (text == null) {
            return false;
        }
        String t = text.trim().toLowerCase(Locale.ROOT);
        String l = label.toLowerCase(Locale.ROOT);
        int space = l.indexOf(' ');
        return t.equals(l) || (space > 0 && t.equals(l.substring(0, space)));
    }
}
