package org.lagsim.optics;

/** The LAG SIM grating set shown on the SLM: the normal SIM patterns or the finer TIRF-SIM patterns. */
public enum SlmMode {
    SIM("SIM"),
    TIRF_SIM("TIRF-SIM");

    private final String label;

    SlmMode(String label) { this.label = label; }

    public String label() { return label; }

    public static SlmMode fromLabel(String s) {
        for (SlmMode m : values()) if (m.label.equalsIgnoreCase(s.trim()) || m.name().equalsIgnoreCase(s.trim())) return m;
        throw new IllegalArgumentException("unknown SLM mode '" + s + "': use SIM or TIRF-SIM");
    }
}
