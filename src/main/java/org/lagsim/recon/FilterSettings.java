package org.lagsim.recon;

import java.util.Locale;

/**
 * Filter parameters as the user knows them from the thesis: the filter scheme, Wiener parameter w,
 * apodisation cutoff (1 = widefield OTF cutoff, 2 = full doubling) and strength (0 = top hat,
 * 1/sqrt(2) = triangle, larger = narrower), RL steps, and OTF attenuation for optical sectioning
 * with its strength (notch depth, 0..1) and FWHM (notch width in cycles per micrometre).
 */
public final class FilterSettings {
    public static final FilterSettings DEFAULT = builder().build();

    private final FilterScheme scheme;
    private final double wienerParameter;
    private final double apoCutoff;
    private final double apoStrength;
    private final int rlSteps;
    private final boolean attenuation;
    private final double attStrength;
    private final double attFwhm;

    private FilterSettings(Builder b) {
        this.scheme = b.scheme;
        this.wienerParameter = b.wienerParameter;
        this.apoCutoff = b.apoCutoff;
        this.apoStrength = b.apoStrength;
        this.rlSteps = b.rlSteps;
        this.attenuation = b.attenuation;
        this.attStrength = b.attStrength;
        this.attFwhm = b.attFwhm;
        validate();
    }

    private void validate() {
        if (scheme == null) throw new IllegalArgumentException("choose a filter scheme");
        if (!(wienerParameter > 0 && wienerParameter <= 10))
            throw new IllegalArgumentException("Wiener parameter " + wienerParameter + " is outside (0, 10]: typical values are 0.01 (little filtering) to 1 (strong)");
        if (!(apoCutoff >= 0.5 && apoCutoff <= 2.5))
            throw new IllegalArgumentException("apodisation cutoff " + apoCutoff + " is outside 0.5..2.5: 1 is the widefield cutoff, 2 full doubling");
        if (!(apoStrength >= 0 && apoStrength <= 10))
            throw new IllegalArgumentException("apodisation strength " + apoStrength + " is outside 0..10: 0 is a top hat, 0.71 a triangle");
        if (rlSteps < 1 || rlSteps > 200)
            throw new IllegalArgumentException("RL steps " + rlSteps + " is outside 1..200: 5 is a good start");
        if (!(attStrength >= 0 && attStrength < 1))
            throw new IllegalArgumentException("attenuation strength " + attStrength + " is outside 0..1 (exclusive): 0.995 is typical");
        if (!(attFwhm > 0 && attFwhm <= 20))
            throw new IllegalArgumentException("attenuation FWHM " + attFwhm + " /um is outside (0, 20]: 1.2 is typical");
        if (attenuation && scheme.rlOut())
            throw new IllegalArgumentException("OTF attenuation cannot be combined with RL out (" + scheme.label()
                    + "): for optical sectioning use \"" + FilterScheme.RL_WIENER.label() + "\"");
    }

    public static Builder builder() { return new Builder(); }

    public Builder toBuilder() {
        Builder b = new Builder();
        b.scheme = scheme;
        b.wienerParameter = wienerParameter;
        b.apoCutoff = apoCutoff;
        b.apoStrength = apoStrength;
        b.rlSteps = rlSteps;
        b.attenuation = attenuation;
        b.attStrength = attStrength;
        b.attFwhm = attFwhm;
        return b;
    }

    public FilterScheme scheme() { return scheme; }
    public double wienerParameter() { return wienerParameter; }
    public double apoCutoff() { return apoCutoff; }
    public double apoStrength() { return apoStrength; }
    public int rlSteps() { return rlSteps; }
    public boolean attenuation() { return attenuation; }
    public double attStrength() { return attStrength; }
    public double attFwhm() { return attFwhm; }

    @Override
    public String toString() {
        return String.format(Locale.ROOT,
                "filter=%s, Wiener parameter=%.4g, apodisation cutoff=%.3g, apodisation strength=%.3g, RL steps=%d, OTF attenuation=%s, attenuation strength=%.4g, attenuation FWHM=%.3g /um",
                scheme.label(), wienerParameter, apoCutoff, apoStrength, rlSteps, attenuation, attStrength, attFwhm);
    }

    @Override
    public boolean equals(Object o) { return o instanceof FilterSettings && o.toString().equals(toString()); }

    @Override
    public int hashCode() { return toString().hashCode(); }

    /** Mutable builder; build() validates. */
    public static final class Builder {
        private FilterScheme scheme = FilterScheme.WIENER;
        private double wienerParameter = 0.05;
        private double apoCutoff = 2.0;
        private double apoStrength = 1.0;
        private int rlSteps = 5;
        private boolean attenuation = false;
        private double attStrength = 0.995;
        private double attFwhm = 1.2;

        public Builder scheme(FilterScheme v) { scheme = v; return this; }
        public Builder wienerParameter(double v) { wienerParameter = v; return this; }
        public Builder apoCutoff(double v) { apoCutoff = v; return this; }
        public Builder apoStrength(double v) { apoStrength = v; return this; }
        public Builder rlSteps(int v) { rlSteps = v; return this; }
        public Builder attenuation(boolean v) { attenuation = v; return this; }
        public Builder attStrength(double v) { attStrength = v; return this; }
        public Builder attFwhm(double v) { attFwhm = v; return this; }
        public FilterSettings build() { return new FilterSettings(this); }
    }
}
