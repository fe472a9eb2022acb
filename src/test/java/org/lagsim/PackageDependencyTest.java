package org.lagsim;

import org.junit.jupiter.api.Test;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.HashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

/**
 * The layering rules of DESIGN.md, read from the main sources' imports (and fully qualified
 * references): the core packages use neither ImageJ nor AWT, and no two packages depend on each
 * other, directly or through others.
 */
class PackageDependencyTest {
    /** Packages that must run without ImageJ or AWT (scripts, other hosts, plain unit tests). */
    private static final Set<String> CORE = new HashSet<>(Arrays.asList(
            "optics", "fourier", "model", "estimate", "recon", "simulate", "layout", "batch", "fpb", "check", "align", "io"));

    private static final Path MAIN = Paths.get("src/main/java/org/lagsim");
    private static final Pattern INTERNAL = Pattern.compile("\\borg\\.lagsim\\.([a-z]+)\\.");
    private static final Pattern FOREIGN = Pattern.compile("^import\\s+(static\\s+)?(ij|java\\.awt|javax\\.swing)\\.", Pattern.MULTILINE);

    @Test
    void corePackagesUseNeitherImageJNorAwt() throws IOException {
        List<String> offenders = new ArrayList<>();
        for (Path f : sources()) {
            String pkg = packageOf(f);
            if (!CORE.contains(pkg)) continue;
            Matcher m = FOREIGN.matcher(read(f));
            if (m.find()) offenders.add(MAIN.relativize(f) + " imports " + m.group(2));
        }
        assertTrue(offenders.isEmpty(), "core classes must not use ImageJ or AWT: " + offenders);
    }

    /** ImageJ and AWT code lives in ij and plugins only; the command line reaches the Fiji path through ij, with no ImageJ code of its own. */
    @Test
    void onlyIjAndPluginsUseImageJOrAwt() throws IOException {
        List<String> offenders = new ArrayList<>();
        for (Path f : sources()) {
            String pkg = packageOf(f);
            if (pkg.equals("ij") || pkg.equals("plugins")) continue;
            Matcher m = FOREIGN.matcher(read(f));
            if (m.find()) offenders.add(MAIN.relativize(f) + " imports " + m.group(2));
        }
        assertTrue(offenders.isEmpty(), "ImageJ and AWT belong in org.lagsim.ij and org.lagsim.plugins: " + offenders);
    }

    @Test
    void packagesDoNotDependOnEachOtherInACircle() throws IOException {
        Map<String, Set<String>> uses = graph();
        // Any package that can reach itself through the graph is on a cycle.
        List<String> cycles = new ArrayList<>();
        for (String start : uses.keySet()) {
            List<String> path = cycleFrom(start, uses);
            if (path != null) cycles.add(String.join(" -> ", path));
        }
        assertEquals(new ArrayList<String>(), cycles, "package cycles; graph: " + uses);
    }

    @Test
    void theGraphIsReadFromTheSources() throws IOException {
        // Guards the test itself: a broken reader would find no edges and pass the cycle test vacuously.
        Map<String, Set<String>> uses = graph();
        assertTrue(uses.getOrDefault("recon", new TreeSet<>()).contains("model"), "recon should use model: " + uses);
        assertTrue(uses.getOrDefault("plugins", new TreeSet<>()).contains("ij"), "plugins should use ij: " + uses);
    }

    private static Map<String, Set<String>> graph() throws IOException {
        Map<String, Set<String>> uses = new TreeMap<>();
        for (Path f : sources()) {
            String pkg = packageOf(f);
            Set<String> out = uses.computeIfAbsent(pkg, k -> new TreeSet<>());
            Matcher m = INTERNAL.matcher(stripComments(read(f)));
            while (m.find()) if (!m.group(1).equals(pkg)) out.add(m.group(1));
        }
        return uses;
    }

    private static List<String> cycleFrom(String start, Map<String, Set<String>> uses) {
        return search(start, start, uses, new ArrayList<>(Arrays.asList(start)), new HashSet<>());
    }

    private static List<String> search(String start, String at, Map<String, Set<String>> uses, List<String> path, Set<String> seen) {
        for (String next : uses.getOrDefault(at, new TreeSet<>())) {
            if (next.equals(start)) {
                List<String> p = new ArrayList<>(path);
                p.add(start);
                return p;
            }
            if (!seen.add(next)) continue;
            path.add(next);
            List<String> found = search(start, next, uses, path, seen);
            if (found != null) return found;
            path.remove(path.size() - 1);
        }
        return null;
    }

    private static List<Path> sources() throws IOException {
        try (Stream<Path> s = Files.walk(MAIN)) {
            List<Path> out = new ArrayList<>();
            s.filter(p -> p.toString().endsWith(".java")).forEach(out::add);
            assertTrue(out.size() > 20, "main sources not found under " + MAIN.toAbsolutePath());
            return out;
        }
    }

    private static String packageOf(Path f) { return MAIN.relativize(f).getName(0).toString(); }

    private static String read(Path f) throws IOException { return new String(Files.readAllBytes(f), "UTF-8"); }

    private static String stripComments(String s) {
        return s.replaceAll("(?s)/\\*.*?\\*/", "").replaceAll("//[^\n]*", "");
    }
}
