package org.lagsim.ij;

import ij.Macro;

import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Set;

/**
 * The key=value options of a macro call (run("Fast LAG SIM", "lens=[100X oil TIRF] wiener=0.05")),
 * read the way ImageJ's GenericDialog reads them: a key is the first word of a field's label in
 * lower case, a value with spaces is in [brackets], a ticked checkbox is its bare key. Unlike
 * GenericDialog it reports keys that no field has, so a typo does not silently fall back to a default.
 */
public final class MacroOptions {
    private final String options;

    public MacroOptions(String options) { this.options = options == null ? "" : options; }

    /** The options of the running macro call on this thread, or null outside a macro call. */
    public static MacroOptions current() {
        String o = Macro.getOptions();
        return o == null ? null : new MacroOptions(o);
    }

    /** The macro key of a dialog label, as GenericDialog derives it. */
    public static String keyOf(String label) { return Macro.trimKey(label); }

    public boolean has(String key) { return keys().contains(key); }

    /** The value of key=value, or null when the key is absent (a bare key has value ""). */
    public String value(String key) {
        if (!has(key)) return null;
        String v = Macro.getValue(" " + options, key, null);
        return v == null ? "" : v;
    }

    /** The keys in the order given. */
    public Set<String> keys() {
        Set<String> keys = new LinkedHashSet<>();
        String s = options;
        int i = 0, n = s.length();
        while (i < n) {
            while (i < n && s.charAt(i) == ' ') i++;
            int start = i;
            while (i < n && s.charAt(i) != '=' && s.charAt(i) != ' ') i++;
            if (i > start) keys.add(s.substring(start, i).toLowerCase(Locale.ROOT));
            if (i < n && s.charAt(i) == '=') {
                i++;
                if (i < n && s.charAt(i) == '[') {
                    int close = s.indexOf(']', i);
                    i = close < 0 ? n : close + 1;
                } else {
                    while (i < n && s.charAt(i) != ' ') i++;
                }
            }
        }
        return keys;
    }

    /**
     * @throws IllegalArgumentException listing the unknown keys and the accepted ones
     */
    public void checkKnown(String command, Set<String> accepted) {
        List<String> unknown = new ArrayList<>();
        for (String k : keys()) if (!accepted.contains(k)) unknown.add(k);
        if (!unknown.isEmpty())
            throw new IllegalArgumentException(command + ": unknown macro key(s) " + unknown + "; the keys of this command are "
                    + accepted + " (see docs/macro-reference.md)");
    }
}
