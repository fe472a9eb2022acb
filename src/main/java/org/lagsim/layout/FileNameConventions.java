package org.lagsim.layout;

import org.lagsim.optics.Lens;
import org.lagsim.optics.ResolutionTable;
import org.lagsim.optics.SlmMode;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * What the LAG SIM naming convention tells about a file: laser lines as separate number tokens
 * (cells_488_561.tif -> emission 525 and 600 nm, one per channel in order), the lens (a "60x" or
 * "100x" token) and TIRF-SIM mode (a "tirf" token together with the 100X lens or "tsim").
 */
public final class FileNameConventions {
    // A 3-digit number bounded by start/end or a non-alphanumeric separator, optionally followed by "nm".
    private static final Pattern NUMBER = Pattern.compile("(?<![0-9A-Za-z])(\\d{3})(?:nm)?(?![0-9A-Za-z])", Pattern.CASE_INSENSITIVE);
    private static final Pattern LENS_60 = Pattern.compile("(?<![0-9A-Za-z])60x(?![0-9])", Pattern.CASE_INSENSITIVE);
    private static final Pattern LENS_100 = Pattern.compile("(?<![0-9A-Za-z])100x(?![0-9])", Pattern.CASE_INSENSITIVE);
    private static final Pattern TSIM = Pattern.compile("(?<![A-Za-z])(tsim|tirf-?sim)(?![A-Za-z])", Pattern.CASE_INSENSITIVE);

    private FileNameConventions() {}

    /** Emission wavelengths (nm) of the laser-line tokens in the name, in order of appearance; empty when none. */
    public static List<Double> emissions(String fileName) {
        List<Double> out = new ArrayList<>();
        Matcher m = NUMBER.matcher(baseName(fileName));
        while (m.find()) {
            double em = ResolutionTable.emissionForLaser(Integer.parseInt(m.group(1)));
            if (!Double.isNaN(em)) out.add(em);
        }
        return out;
    }

    /** The lens named in the file name, or null. */
    public static Lens lens(String fileName) {
        String b = baseName(fileName);
        boolean is60 = LENS_60.matcher(b).find(), is100 = LENS_100.matcher(b).find();
        if (is60 == is100) return null;
        return is60 ? Lens.WATER_60X : Lens.TIRF_100X;
    }

    /** TIRF-SIM when the name says so, else null (unknown). */
    public static SlmMode slmMode(String fileName) {
        return TSIM.matcher(baseName(fileName)).find() ? SlmMode.TIRF_SIM : null;
    }

    /** The file name without folders and extension. */
    public static String baseName(String fileName) {
        String s = fileName.replace('\\', '/');
        s = s.substring(s.lastIndexOf('/') + 1);
        String lower = s.toLowerCase(Locale.ROOT);
        for (String ext : new String[] {".ome.tiff", ".ome.tif", ".tiff", ".tif"})
            if (lower.endsWith(ext)) return s.substring(0, s.length() - ext.length());
        int dot = s.lastIndexOf('.');
        return dot > 0 ? s.substring(0, dot) : s;
    }
}
