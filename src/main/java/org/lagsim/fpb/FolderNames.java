package org.lagsim.fpb;

import java.util.Locale;

/**
 * Turns a user-typed name into one that is safe as a folder name, a file prefix and a URL path segment on
 * every platform and web host: letters, digits, '-' and '_' only.
 */
public final class FolderNames {

    static final int MAX_LENGTH = 64;
    private static final String[] RESERVED = {"con", "prn", "aux", "nul", "com1", "com2", "com3", "com4",
        "lpt1", "lpt2", "lpt3"};

    private FolderNames() {
    }

    /** The corrected name; equal to {@code name} when it was already valid. */
    public static String correct(String name) {
        String in = name == null ? "" : name.trim();
        StringBuilder sb = new StringBuilder();
        for (int i = 0; i < in.length(); i++) {
            char c = in.charAt(i);
            boolean ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' || c == '_';
            if (ok) {
                sb.append(c);
            } else if (sb.length() > 0 && sb.charAt(sb.length() - 1) != '_') {
                sb.append('_');
            }
        }
        while (sb.length() > 0 && (sb.charAt(sb.length() - 1) == '_' || sb.charAt(sb.length() - 1) == '-')) {
            sb.setLength(sb.length() - 1);
        }
        String out = sb.length() > MAX_LENGTH ? sb.substring(0, MAX_LENGTH) : sb.toString();
        if (out.isEmpty()) {
            out = "volume";
        }
        for (String r : RESERVED) {
            if (out.toLowerCase(Locale.ROOT).equals(r)) {
                out = out + "_volume";
            }
        }
        return out;
    }

    public static boolean isValid(String name) {
        return name != null && name.equals(correct(name));
    }
}
