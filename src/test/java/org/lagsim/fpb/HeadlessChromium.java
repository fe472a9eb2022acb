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
        Path profile = Files.createTempDirectory(work, "profile");
        Path shot = work.resolve("shot-" + System.nanoTime() + ".png");
        List<String> cmd = Arrays.asList(chromium.toString(), "--headless", "--no-sandbox", "--use-gl=swiftshader",
            "--enable-unsafe-swiftshader", "--disable-background-networking", "--disable-component-update",
            "--disable-sync", "--no-first-run", "--disable-gpu-sandbox", "--hide-scrollbars",
            "--user-data-dir=" + profile, "--window-size=" + width + "," + height, "--virtual-time-budget=10000",
            "--screenshot=" + shot, url);
        ProcessBuilder pb = new ProcessBuilder(cmd).redirectErrorStream(true)
            .redirectOutput(work.resolve("chromium.log").toFile());
        Process p = pb.start();
        try {
            if (!p.waitFor(45, TimeUnit.SECONDS)) {
                p.destroyForcibly();
                throw new IOException("Chromium did not finish within 45 s for " + url);
            }
        } catch (InterruptedException e) {
            p.destroyForcibly();
            Thread.currentThread().interrupt();
            throw new IOException("Interrupted while waiting for Chromium.", e);
        }
        File f = shot.toFile();
        if (!f.isFile()) {
            throw new IOException("Chromium wrote no screenshot for " + url + "; see " + work.resolve("chromium.log"));
        }
        return ImageIO.read(f);
    }
}
