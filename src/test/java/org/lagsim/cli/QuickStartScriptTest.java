package org.lagsim.cli;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

import java.io.File;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import static org.junit.jupiter.api.Assertions.*;

/**
 * scripts/lagsim passes the JVM options the benchmark measures as "quick start", and chooses them
 * as documented: quick for ordinary inputs, the default compilers for large inputs and the
 * benchmark. The script is run with a stand-in `java` that prints its arguments.
 */
class QuickStartScriptTest {
    private static final Path SCRIPT = Path.of("scripts/lagsim");

    @TempDir
    Path dir;

    @Test
    void scriptOptionsAreTheBenchmarkedOnes() throws Exception {
        Matcher m = Pattern.compile("(?m)^quick=\"([^\"]*)\"").matcher(Files.readString(SCRIPT));
        assertTrue(m.find(), "scripts/lagsim sets quick=\"...\"");
        assertEquals(String.join(" ", FreshProcesses.QUICK_START), m.group(1));
    }

    @Test
    void quickForSmallInputsFullForLargeOnesAndTheBenchmark() throws Exception {
        Path bin = Files.createDirectories(dir.resolve("bin"));
        Path java = bin.resolve("java");
        Files.writeString(java, "#!/usr/bin/env bash\necho \"$@\"\n");
        assertTrue(java.toFile().setExecutable(true));
        Path jar = Files.write(dir.resolve("cli.jar"), new byte[0]);
        Path input = Files.write(dir.resolve("raw.tif"), new byte[3 << 20]);
        String quick = String.join(" ", FreshProcesses.QUICK_START);

        String small = run(bin, jar, null, "estimate", "--input", input.toString());
        assertTrue(small.startsWith(quick + " "), small);
        assertTrue(small.contains("-jar " + jar + " estimate --input " + input), small);

        String large = run(bin, jar, "2", "reconstruct", "--input", input.toString(), "--output", "x.tif");
        assertFalse(large.contains("TieredStopAtLevel"), large);
        assertTrue(large.contains("reconstruct --input " + input + " --output x.tif"), large);

        String bench = run(bin, jar, null, "benchmark", "--sizes", "512");
        assertFalse(bench.contains("TieredStopAtLevel"), bench);

        // --input=FILE is read for the size too.
        String largeEquals = run(bin, jar, "2", "reconstruct", "--input=" + input, "--output", "x.tif");
        assertFalse(largeEquals.contains("TieredStopAtLevel"), largeEquals);
        // A collector the user chose replaces the serial one (the JVM refuses two).
        String g1 = run(bin, jar, null, "-XX:+UseG1GC", "estimate", "--input", input.toString());
        assertTrue(g1.contains("TieredStopAtLevel=1"), g1);
        assertFalse(g1.contains("UseSerialGC"), g1);
        assertTrue(g1.contains("-XX:+UseG1GC"), g1);
    }

    /** Runs the script; a first argument starting with -XX: goes to LAGSIM_JAVA_OPTS instead. */
    private String run(Path bin, Path jar, String fullJitMb, String... args) throws Exception {
        String javaOpts = null;
        if (args.length > 0 && args[0].startsWith("-XX:")) {
            javaOpts = args[0];
            args = java.util.Arrays.copyOfRange(args, 1, args.length);
        }
        String[] cmd = new String[args.length + 2];
        cmd[0] = "bash";
        cmd[1] = SCRIPT.toString();
        System.arraycopy(args, 0, cmd, 2, args.length);
        ProcessBuilder pb = new ProcessBuilder(cmd).redirectErrorStream(true);
        pb.environment().put("PATH", bin + File.pathSeparator + pb.environment().getOrDefault("PATH", ""));
        pb.environment().put("LAGSIM_JAR", jar.toString());
        pb.environment().remove("LAGSIM_JIT");
        pb.environment().remove("LAGSIM_JAVA_OPTS");
        pb.environment().remove("_JAVA_OPTIONS");
        pb.environment().remove("JAVA_TOOL_OPTIONS");
        if (javaOpts != null) pb.environment().put("LAGSIM_JAVA_OPTS", javaOpts);
        if (fullJitMb != null) pb.environment().put("LAGSIM_FULL_JIT_MB", fullJitMb);
        else pb.environment().remove("LAGSIM_FULL_JIT_MB");
        Process p = pb.start();
        String out = new String(p.getInputStream().readAllBytes(), StandardCharsets.UTF_8).trim();
        assertEquals(0, p.waitFor(), out);
        return out;
    }
}
