package org.lagsim.plugins;

import org.junit.jupiter.api.Test;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;

import static org.junit.jupiter.api.Assertions.*;

class CommandsTest {
    /** What guarded logs (IJ.log prints to stdout without an ImageJ window). */
    private static String guardedLog(Commands.Body body) {
        PrintStream old = System.out;
        ByteArrayOutputStream b = new ByteArrayOutputStream();
        System.setOut(new PrintStream(b, true));
        try {
            Commands.guarded("Fast LAG SIM", body);
        } finally {
            System.setOut(old);
        }
        return new String(b.toByteArray(), StandardCharsets.UTF_8);
    }

    @Test
    void aMissingDependencyNamesItsJarAndWhereItGoes() {
        String log = guardedLog(() -> { throw new NoClassDefFoundError("org/jtransforms/fft/FloatFFT_2D"); });
        assertTrue(log.contains("Fast LAG SIM: ERROR: a library LAG SIM needs is missing: JTransforms-3.1.jar (class org.jtransforms.fft.FloatFFT_2D "
                + "not found). Copy JTransforms-3.1.jar into Fiji.app/jars/ and restart Fiji"), log);
        assertTrue(guardedLog(() -> { throw new NoClassDefFoundError("com/google/gson/GsonBuilder"); }).contains("gson-2.11.0.jar"));
        assertTrue(guardedLog(() -> { throw new NoClassDefFoundError("pl/edu/icm/jlargearrays/ConcurrencyUtils"); }).contains("JLargeArrays-1.5.jar"));
        assertTrue(guardedLog(() -> { throw new NoClassDefFoundError("org/apache/commons/math3/util/FastMath"); }).contains("commons-math3"));
    }

    @Test
    void everyThrowableBecomesAMessage() {
        assertTrue(guardedLog(() -> { throw new StackOverflowError(); }).contains("Fast LAG SIM: ERROR: java.lang.StackOverflowError"));
        assertTrue(guardedLog(() -> { throw new OutOfMemoryError("Java heap space"); }).contains("out of memory: give ImageJ more"));
        assertTrue(guardedLog(() -> { throw new NoClassDefFoundError("org/lagsim/recon/Gone"); })
                .contains("LAG SIM is not installed completely"));
    }

    /**
     * ImageJ swallows what a plugin's run throws, so every menu command must pass its work through
     * {@link Commands#guarded} (the FPBioimage Helper once caught only its own exceptions: a missing gson jar
     * or running out of memory in a 4D export said nothing).
     */
    @Test
    void everyMenuCommandRunsItsWorkThroughGuarded() throws java.io.IOException {
        java.nio.file.Path dir = java.nio.file.Paths.get("src/main/java/org/lagsim/plugins");
        int commands = 0;
        try (java.util.stream.Stream<java.nio.file.Path> files = java.nio.file.Files.list(dir)) {
            for (java.nio.file.Path f : (Iterable<java.nio.file.Path>) files::iterator) {
                String src = new String(java.nio.file.Files.readAllBytes(f), StandardCharsets.UTF_8);
                if (!src.contains("implements PlugIn")) continue;
                commands++;
                int run = src.indexOf("public void run(String arg)");
                assertTrue(run >= 0, f + " has no run(String)");
                int end = src.indexOf("\n    }\n", run);
                assertTrue(src.substring(run, end).contains("Commands.guarded(") || src.substring(run, end).contains(" guarded("),
                        f.getFileName() + ": run(String) must pass its work through Commands.guarded");
            }
        }
        assertTrue(commands >= 8, "found " + commands + " menu commands");
    }
}
