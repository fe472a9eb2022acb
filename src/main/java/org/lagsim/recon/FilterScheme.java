package org.lagsim.recon;

import java.util.Locale;

/**
 * The four filter schemes of the thesis: Richardson-Lucy (RL) deconvolution optionally on the raw
 * input, and either the generalised Wiener filter or RL on the combined bands as output stage.
 */
public enum FilterScheme {
    WIENER("Wiener out", "wiener", false, false),
    RL("RL out", "rl", false, true),
    RL_WIENER("RL in + Wiener out", "rl-wiener", true, false),
    RL_RL("RL in + RL out", "rl-rl", true, true);

    private final String label;
    private final String key;
    private final boolean rlIn;
    private final boolean rlOut;

    FilterScheme(String label, String key, boolean rlIn, boolean rlOut) {
        this.label = label;
        this.key = key;
        this.rlIn = rlIn;
        this.rlOut = rlOut;
    }

    /** Name shown in dialogs and docs. */
    public String label() { return label; }

    /** Short name for the command line and macros. */
    public String key() { return key; }

    public boolean rlIn() { return rlIn; }
    public boolean rlOut() { return rlOut; }

    public static String[] labels() {
        FilterScheme[] v = values();
        String[] s = new String[v.length];
        for (int i = 0; i < v.length; i++) s[i] = v[i].label;
        return s;
    }

    /** Accepts the label, the short key or the enum name, case-insensitively. */
    public static FilterScheme parse(String s) {
        String t = s.trim().toLowerCase(Locale.ROOT);
        for (FilterScheme f : values())
            if (f.label.toLowerCase(Locale.ROOT).equals(t) || f.key.equals(t) || f.name().toLowerCase(Locale.ROOT).equals(t)) return f;
        throw new IllegalArgumentException("unknown filter scheme '" + s + "': use one of wiener, rl, rl-wiener, rl-rl");
    }
}
