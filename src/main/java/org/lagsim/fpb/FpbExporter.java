package org.lagsim.fpb;

import com.google.gson.JsonObject;

import java.io.BufferedOutputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.nio.file.StandardCopyOption;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.ThreadLocalRandom;

/**
 * Writes an FPBioimage folder ({@code <name>/} with eight atlases, jsonInfo.json, index.html and the
 * bundled viewer) from a display-ready volume. Files go to a hidden temporary folder first, which is
 * renamed only when everything is written, so a failed export never leaves a half folder under the name.
 */
public final class FpbExporter {

    /** Viewer files copied beside the atlases for the bundled viewer. */
    static final String[] VIEWER_FILES = {"fpb-viewer.js", "fpb-viewer.css"};
    private static final String RESOURCES = "/org/lagsim/fpb/viewer/";

    private FpbExporter() {
    }

    /** What an export wrote, with the notes (corrected name, resampling) worth telling the user. */
    public static final class Result {
        private final Path folder;
        private final AtlasLayout layout;
        private final List<String> notes;
        private final long millis;

        Result(Path folder, AtlasLayout layout, List<String> notes, long millis) {
            this.folder = folder;
            this.layout = layout;
            this.notes = Collections.unmodifiableList(new ArrayList<>(notes));
            this.millis = millis;
        }

        public Path folder() { return folder; }
        public AtlasLayout layout() { return layout; }
        public List<String> notes() { return notes; }
        public long millis() { return millis; }
        public Path indexPage() { return folder.resolve("index.html"); }
    }

    /**
     * Size in x, y, z after fitting {@code limit}: x and y shrink by one common factor so the slice keeps
     * its shape, z independently (the voxel size then records the change).
     */
    public static int[] fitToLimit(int width, int height, int depth, int limit) {
        int w = width;
        int h = height;
        if (Math.max(width, height) > limit) {
            double s = (double) limit / Math.max(width, height);
            w = Math.max(1, Math.min(limit, (int) Math.round(width * s)));
            h = Math.max(1, Math.min(limit, (int) Math.round(height * s)));
        }
        return new int[] {w, h, Math.min(depth, limit)};
    }

    /**
     * Exports {@code volume} (already at its final size, within the size limit) whose voxels measure
     * {@code voxelSize} = {x, y, z} in any one unit.
     */
    public static Result export(RgbVolume volume, double[] voxelSize, FpbSettings settings) throws IOException {
        long start = System.nanoTime();
        List<String> notes = new ArrayList<>();
        if (volume.depth() < 2) {
            throw new IllegalArgumentException("The image is a single 2D plane: FPBioimage shows 3D volumes, so export a "
                + "stack with at least 2 slices (for a time series, use Image > Hyperstacks > Re-order to make time the Z axis).");
        }
        int limit = settings.sizeLimit();
        if (volume.width() > limit || volume.height() > limit || volume.depth() > limit) {
            throw new IllegalArgumentException("Volume " + volume.width() + " x " + volume.height() + " x " + volume.depth()
                + " exceeds the size limit of " + limit + ": resample it first (FpbExporter.fitToLimit gives the size).");
        }
        for (double v : voxelSize) {
            if (!(v > 0) || Double.isInfinite(v)) {
                throw new IllegalArgumentException("Voxel size " + v + " is not a positive number: set it in Image > Properties.");
            }
        }
        String name = settings.folderName();
        if (!name.equals(settings.name().trim())) {
            notes.add("Name '" + settings.name() + "' is not a valid folder name; using '" + name + "'.");
        }
        Path parent = Paths.get(settings.outputFolder()).toAbsolutePath().normalize();
        Path target = parent.resolve(name);
        if (Files.exists(target)) {
            if (!settings.overwrite()) {
                throw new IllegalArgumentException("Folder " + target + " already exists: choose another name or output "
                    + "folder, or tick 'Overwrite' to replace an earlier export.");
            }
            if (!Files.isRegularFile(target.resolve("jsonInfo.json"))) {
                throw new IllegalArgumentException("Folder " + target + " exists and is not an FPBioimage export (it has no "
                    + "jsonInfo.json), so it is not overwritten: choose another name or output folder.");
            }
        }
        Files.createDirectories(parent);

        // Pre-padding to the power-of-two tile means the v4 viewer stretches exactly the data over its box.
        int pw = AtlasLayout.ceilPowerOfTwo(volume.width());
        int ph = AtlasLayout.ceilPowerOfTwo(volume.height());
        RgbVolume padded = volume.padTo(pw, ph);
        AtlasLayout layout = AtlasLayout.of(pw, ph, volume.depth());
        if (layout.atlasWidth() > 4096 || layout.atlasHeight() > 4096) {
            notes.add(String.format(Locale.ROOT, "Atlases are %d x %d pixels; some devices load at most 4096 x 4096: "
                + "lower the size limit if the page stays blank.", layout.atlasWidth(), layout.atlasHeight()));
        }
        int[][] atlases = AtlasPacker.pack(padded, layout);

        Path temp = parent.resolve("." + name + ".partial-" + Long.toHexString(ThreadLocalRandom.current().nextLong() >>> 16));
        Files.createDirectory(temp);
        try {
            writeAtlases(atlases, layout, temp, name, settings.alpha());
            JsonObject json = FpbJsonInfo.build(name, layout, volume.width(), volume.height(), voxelSize, settings);
            String jsonText = FpbJsonInfo.toJson(json);
            Files.write(temp.resolve("jsonInfo.json"), jsonText.getBytes(StandardCharsets.UTF_8));
            Files.write(temp.resolve("index.html"), indexPage(name, jsonText, settings).getBytes(StandardCharsets.UTF_8));
            if (settings.viewer() == ViewerChoice.BUNDLED) {
                for (String f : VIEWER_FILES) {
                    Files.write(temp.resolve(f), resource(f));
                }
            }
            if (Files.exists(target)) {
                deleteTree(target);
                notes.add("Replaced the earlier export in " + target + ".");
            }
            move(temp, target);
        } catch (IOException | RuntimeException e) {
            deleteTree(temp);
            throw e;
        }
        return new Result(target, layout, notes, (System.nanoTime() - start) / 1_000_000);
    }

    private static void writeAtlases(int[][] atlases, AtlasLayout layout, Path folder, String name, boolean alpha)
        throws IOException {
        int threads = Math.max(1, Math.min(atlases.length, Runtime.getRuntime().availableProcessors()));
        ExecutorService pool = Executors.newFixedThreadPool(threads, r -> {
            Thread t = new Thread(r, "fpb-png");
            t.setDaemon(true);
            return t;
        });
        try {
            List<Future<?>> jobs = new ArrayList<>();
            for (int i = 0; i < atlases.length; i++) {
                final int a = i;
                jobs.add(pool.submit(() -> {
                    Path file = folder.resolve(FpbJsonInfo.atlasFileName(name, a));
                    try (OutputStream out = new BufferedOutputStream(Files.newOutputStream(file), 1 << 16)) {
                        PngEncoder.write(atlases[a], layout.atlasWidth(), layout.atlasHeight(), alpha, out);
                    }
                    return null;
                }));
            }
            for (Future<?> f : jobs) {
                try {
                    f.get();
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                    throw new IOException("Interrupted while writing atlases.", e);
                } catch (java.util.concurrent.ExecutionException e) {
                    Throwable c = e.getCause();
                    throw c instanceof IOException ? (IOException) c : new IOException("Writing an atlas failed: " + c, c);
                }
            }
        } finally {
            pool.shutdownNow();
        }
    }

    static String indexPage(String name, String jsonText, FpbSettings s) throws IOException {
        String template = new String(resource(s.viewer() == ViewerChoice.BUNDLED ? "index.html" : "index-fpbioimage.html"),
            StandardCharsets.UTF_8);
        // Gson escapes '<' and '>' in strings, so the JSON cannot close the inline script element.
        return template.replace("@TITLE@", name).replace("@CONFIG@", jsonText).replace("@ADDRESS@", s.fpbioimageAddress());
    }

    static byte[] resource(String file) throws IOException {
        try (InputStream in = FpbExporter.class.getResourceAsStream(RESOURCES + file)) {
            if (in == null) {
                throw new IOException("Viewer file " + file + " is missing from the plugin jar: reinstall LAG SIM.");
            }
            ByteArrayOutputStream out = new ByteArrayOutputStream();
            byte[] buf = new byte[1 << 14];
            int n;
            while ((n = in.read(buf)) > 0) {
                out.write(buf, 0, n);
            }
            return out.toByteArray();
        }
    }

    private static void move(Path from, Path to) throws IOException {
        try {
            Files.move(from, to, StandardCopyOption.ATOMIC_MOVE);
        } catch (AtomicMoveNotSupportedException e) {
            Files.move(from, to);
        }
    }

    private static void deleteTree(Path p) throws IOException {
        if (!Files.exists(p)) {
            return;
        }
        if (Files.isDirectory(p) && !Files.isSymbolicLink(p)) {
            try (DirectoryStream<Path> ds = Files.newDirectoryStream(p)) {
                for (Path c : ds) {
                    deleteTree(c);
                }
            }
        }
        Files.delete(p);
    }
}
