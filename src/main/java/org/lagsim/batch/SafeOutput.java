package org.lagsim.batch;

import java.io.IOException;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.ArrayList;
import java.util.Collection;
import java.util.HashSet;
import java.util.List;
import java.util.Set;

/**
 * Writes result files into an output folder so that a crash or cancel never leaves a half-written
 * file under the final name (each file is written under a hidden temporary name, then renamed),
 * and never touches a raw input: a target that is one of the inputs, or any file in an input
 * folder unless that was allowed, is refused.
 */
public final class SafeOutput {
    /** Writes the content to the given (temporary) path. */
    public interface Writer {
        void write(Path path) throws IOException;
    }

    private final Path dir;
    private final Set<Path> inputs = new HashSet<>();
    private final Set<Path> inputDirs = new HashSet<>();
    private final boolean allowInputFolder;
    private final List<Path> written = new ArrayList<>();

    /**
     * @param dir output folder (created when missing)
     * @param inputs raw files that must never be written
     * @param allowInputFolder whether results may go into a folder that holds inputs
     */
    public SafeOutput(Path dir, Collection<Path> inputs, boolean allowInputFolder) throws IOException {
        this.dir = dir.toAbsolutePath().normalize();
        for (Path p : inputs) {
            Path a = p.toAbsolutePath().normalize();
            this.inputs.add(a);
            if (a.getParent() != null) inputDirs.add(a.getParent());
        }
        this.allowInputFolder = allowInputFolder;
        if (!allowInputFolder && inputDirs.contains(this.dir))
            throw new IOException("the output folder " + this.dir + " holds the raw input files: choose another output folder "
                    + "(results never go beside the raw data unless asked)");
        Files.createDirectories(this.dir);
    }

    public Path dir() { return dir; }

    /** Files written so far, in order. */
    public synchronized List<Path> written() { return new ArrayList<>(written); }

    /** Writes one file under its final name in the output folder; returns its path. */
    public Path write(String fileName, Writer writer) throws IOException {
        Path target = dir.resolve(fileName).normalize();
        if (!target.getParent().equals(dir)) throw new IOException("result name '" + fileName + "' leaves the output folder");
        if (inputs.contains(target)) throw new IOException("refusing to write " + target + ": it is a raw input file");
        Path tmp = dir.resolve("." + fileName + ".part");
        try {
            writer.write(tmp);
            if (!Files.isRegularFile(tmp)) throw new IOException("nothing was written for " + fileName);
            try {
                Files.move(tmp, target, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
            } catch (AtomicMoveNotSupportedException e) {
                Files.move(tmp, target, StandardCopyOption.REPLACE_EXISTING);
            }
        } finally {
            Files.deleteIfExists(tmp);
        }
        synchronized (this) { written.add(target); }
        return target;
    }

    /** Writes a UTF-8 text file. */
    public Path writeText(String fileName, String text) throws IOException {
        return write(fileName, p -> Files.write(p, text.getBytes(java.nio.charset.StandardCharsets.UTF_8)));
    }
}
