package org.lagsim.layout;

import java.util.Locale;

/**
 * The order of the 9 raw planes of a SIM frame in the file: phases fastest (a0p0 a0p1 a0p2 a1p0 ...,
 * the LAG SIM default), angles fastest (a0p0 a1p0 a2p0 a0p1 ...), or detected from the data.
 */
public enum RawOrder {
    PHASES_FASTEST("phases fastest"),
    ANGLES_FASTEST("angles fastest"),
    DETECT("detect");

    private final String label;

    RawOrder(String label) { this.label = label; }

    public String label() { return label; }

    /** Position of (angle, phase) among the frame's planes in the file; DETECT has no position. */
    public int planeIndex(int angle, int phase, int nAngles, int nPhases) {
        switch (this) {
            case PHASES_FASTEST: return angle * nPhases + phase;
            case ANGLES_FASTEST: return phase * nAngles + angle;
            default: throw new IllegalStateException("detect the raw order first (RawOrderDetector)");
        }
    }

    public static String[] labels() {
        RawOrder[] v = values();
        String[] s = new String[v.length];
        for (int i = 0; i < v.length; i++) s[i] = v[i].label;
        return s;
    }

    /** Accepts the label ("phases fastest"), its first word ("phases") or the enum name, case-insensitively. */
    public static RawOrder parse(String s) {
        String t = s.trim().toLowerCase(Locale.ROOT).replace('_', ' ');
        for (RawOrder o : values())
            if (o.label.equals(t) || o.label.split(" ")[0].equals(t)) return o;
        throw new IllegalArgumentException("unknown raw order '" + s + "': use phases fastest, angles fastest or detect");
    }
}
