package org.lagsim.fpb;

import com.sun.net.httpserver.HttpServer;

import javax.imageio.ImageIO;
import java.awt.image.BufferedImage;
import java.io.File;
import java.io.IOException;
import java.io.OutputStream;
import java.net.InetAddress;
import java.net.InetSocketAddress;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.concurrent.TimeUnit;

/** Test support: finds Chromium, serves a folder on loopback and takes headless screenshots of pages. */
public final class HeadlessChromium {

    private static final String[] CANDIDATES = {"/usr/bin/chromium", "/usr/bin/chromium-browser",
        "/usr/bin/google-chrome", "/usr/bin/google-chrome-stable"};

    private HeadlessChromium() {
    }

    /** The browser named by -Dlagsim.chromium or $CHROMIUM, else the first installed candidate; null if none. */
    public static Path find() {
        List<String> tries = new ArrayList<>();
        String prop = System.getProperty("lagsim.chromium", System.getenv("CHROMIUM"));
        if (prop != null && !prop.isEmpty()) {
            tries.add(prop);
        }
        tries.addAll(Arrays.asList(CANDIDATES));
        for (String t : tries) {
            Path p = Paths.get(t);
            if (Files.isExecutable(p)) {
                return p;
            }
        }
        return null;
    }

    /** Serves {@code root} read-only on 127.0.0.1 at an ephemeral port. */
    public static HttpServer serve(Path root) throws IOException {
        HttpServer server = HttpServer.create(new InetSocketAddress(InetAddress.getLoopbackAddress(), 0), 0);
        server.createContext("/", exchange -> {
            String path = exchange.getRequestURI().getPath();
            Path file = root.resolve(path.substring(1)).normalize();
            if (Files.isDirectory(file)) {
                file = file.resolve("index.html");
            }
            if (!file.startsWith(root) || !Files.isRegularFile(file)) {
                exchange.sendResponseHeaders(404, -1);
                exchange.close();
                return;
            }
            String name = file.getFileName().toString();
            String type = name.endsWith(".html") ? "text/html; charset=utf-8" : name.endsWith(".js") ? "text/javascript"
                : name.endsWith(".css") ? "text/css" : name.endsWith(".png") ? "image/png" : "application/json";
            byte[] body = Files.readAllBytes(file);
            exchange.getResponseHeaders().set("Content-Type", type);
            exchange.sendResponseHeaders(200, body.length);
            try (OutputStream out = exchange.getResponseBody()) {
                out.write(body);
            }
        });
        server.start();
        return server;
    }

    /** Loads {@code url} in a fresh headless profile and returns the screenshot. */
    public static BufferedImage screenshot(Path chromium, String url, int width, int height, Path work) throws IOException {
        Path shot = work.resolve("shot-" + System.nanoTime() + ".png");
        run(chromium, url, width, height, work, "--screenshot=" + shot);
        File f = shot.toFile();
        if (!f.isFile()) {
            throw new IOException("Chromium wrote no screenshot for " + url + "; see " + work.resolve("chromium.log"));
        }
        BufferedImage img = ImageIO.read(f);
        Files.delete(shot);
        return img;
    }

    /** Loads {@code url} and returns the DOM as serialised after the page's scripts ran. */
    public static String dumpDom(Path chromium, String url, int width, int height, Path work) throws IOException {
        return run(chromium, url, width, height, work, "--dump-dom");
    }

    private static String run(Path chromium, String url, int width, int height, Path work, String action) throws IOException {
        Path profile = Files.createTempDirectory(work, "profile");
        Path stdout = work.resolve("chromium-out.txt");
        List<String> cmd = Arrays.asList(chromium.toString(), "--headless", "--no-sandbox", "--use-gl=swiftshader",
            "--enable-unsafe-swiftshader", "--disable-background-networking", "--disable-component-update",
            "--disable-sync", "--no-first-run", "--disable-gpu-sandbox", "--hide-scrollbars",
            "--user-data-dir=" + profile, "--window-size=" + width + "," + height, "--virtual-time-budget=10000",
            action, url);
        Process p = new ProcessBuilder(cmd).redirectOutput(stdout.toFile())
            .redirectError(work.resolve("chromium.log").toFile()).start();
        try {
            if (!p.waitFor(45, TimeUnit.SECONDS)) {
                p.destroyForcibly();
                throw new IOException("Chromium did not finish within 45 s for " + url);
            }
        } catch (InterruptedException e) {
            p.destroyForcibly();
            Thread.currentThread().interrupt();
            throw new IOException("Interrupted while waiting for Chromium.", e);
        } finally {
            deleteTree(profile);
        }
        return new String(Files.readAllBytes(stdout), java.nio.charset.StandardCharsets.UTF_8);
    }

    private static void deleteTree(Path p) {
        try (java.util.stream.Stream<Path> s = Files.walk(p)) {
            s.sorted(java.util.Comparator.reverseOrder()).forEach(q -> q.toFile().delete());
        } catch (IOException ignored) {
            // A profile left behind in the build folder is harmless.
        }
    }
}
