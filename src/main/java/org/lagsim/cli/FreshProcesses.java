package org.lagsim.cli;

import java.io.ByteArrayOutputStream;
import java.io.File;
import java.io.IOException;
import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * Runs the command line in new JVMs, as a user's script does: what a user waits for includes the
 * JIT warming up, which the in-process timings (after warm-up runs) leave out.
 */
final class FreshProcesses {
    private static final Pattern PER_FRAME = Pattern.compile("\\(([0-9.]+) ms per frame");

    private FreshProcesses() {}

    /** One finished child: its wall time and what it printed. */
    static final class Run {
        final double wallMs;
        final String output;

        Run(double wallMs, String output) {
            this.wallMs = wallMs;
            this.output = output;
        }

        /** The "(x ms per frame" figure the reconstruct command prints. */
        double perFrameMs() throws CliException {
            Matcher m = PER_FRAME.matcher(output);
            if (!m.find()) throw CliException.input("the reconstruct child printed no per-frame time:\n" + output);
            return Double.parseDouble(m.group(1));
        }
    }

    /**
     * The JVM options scripts/lagsim passes for a process that does a bounded amount of work: only
     * the fast compiler (C1), which compiles in a fraction of the time C2 takes on two cores, and the
     * serial collector. Keep in step with the script (QuickStartScriptTest checks).
     */
    static final List<String> QUICK_START = Arrays.asList("-XX:TieredStopAtLevel=1", "-XX:+UseSerialGC");

    /** Runs the command line with these arguments in a new JVM with this JVM's class path and default options. */
    static Run run(String... args) throws CliException, IOException { return run(Arrays.asList(), args); }

    /** As {@link #run(String...)}, with these JVM options. */
    static Run run(List<String> jvmOptions, String... args) throws CliException, IOException {
        List<String> cmd = new ArrayList<>();
        cmd.add(new File(System.getProperty("java.home"), "bin/java").getPath());
        cmd.addAll(jvmOptions);
        cmd.addAll(Arrays.asList("-Djava.awt.headless=true", "-cp", System.getProperty("java.class.path"), Main.class.getName()));
        cmd.addAll(Arrays.asList(args));
        ProcessBuilder pb = new ProcessBuilder(cmd).redirectErrorStream(true);
        long t0 = System.nanoTime();
        Process p = pb.start();
        String out = readAll(p.getInputStream());
        int code;
        try {
            code = p.waitFor();
        } catch (InterruptedException e) {
            p.destroy();
            Thread.currentThread().interrupt();
            throw CliException.input("interrupted while waiting for a benchmark child process");
        }
        double ms = (System.nanoTime() - t0) / 1e6;
        if (code != 0) throw CliException.input("benchmark child '" + String.join(" ", args) + "' failed (exit " + code + "):\n" + out);
        return new Run(ms, out);
    }

    private static String readAll(InputStream in) throws IOException {
        ByteArrayOutputStream b = new ByteArrayOutputStream();
        byte[] buf = new byte[8192];
        for (int n; (n = in.read(buf)) > 0; ) b.write(buf, 0, n);
        return new String(b.toByteArray(), StandardCharsets.UTF_8);
    }
}
