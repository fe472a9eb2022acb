package org.lagsim.fpb;

import java.io.ByteArrayOutputStream;
import java.io.DataOutputStream;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.util.zip.CRC32;
import java.util.zip.Deflater;
import java.util.zip.DeflaterOutputStream;

/**
 * Minimal PNG writer for 8-bit RGB or RGBA images from packed ARGB ints, so the core can write atlases
 * without AWT or ImageIO. Each row takes the "Up" filter, or none where the row is empty, which suits
 * mostly black atlases of smooth microscopy data. Fastest deflate: on a 512 x 512 x 100 stack it is about 3x
 * faster than the default level for files about 10% larger.
 */
public final class PngEncoder {

    private static final byte[] SIGNATURE = {(byte) 137, 80, 78, 71, 13, 10, 26, 10};

    private PngEncoder() {
    }

    /** Writes {@code argb} (width*height, top row first) as PNG; the alpha byte is kept only when {@code withAlpha}. */
    public static void write(int[] argb, int width, int height, boolean withAlpha, OutputStream out) throws IOException {
        if (argb.length != width * height) {
            throw new IllegalArgumentException("Pixel array holds " + argb.length + " values, not " + width + " x " + height + ".");
        }
        DataOutputStream data = new DataOutputStream(out);
        data.write(SIGNATURE);
        ByteArrayOutputStream header = new ByteArrayOutputStream();
        DataOutputStream h = new DataOutputStream(header);
        h.writeInt(width);
        h.writeInt(height);
        h.writeByte(8);
        h.writeByte(withAlpha ? 6 : 2);
        h.writeByte(0);
        h.writeByte(0);
        h.writeByte(0);
        chunk(data, "IHDR", header.toByteArray());

        int channels = withAlpha ? 4 : 3;
        int stride = width * channels;
        ByteArrayOutputStream compressed = new ByteArrayOutputStream(Math.max(1024, width * height / 8));
        Deflater deflater = new Deflater(Deflater.BEST_SPEED);
        try (DeflaterOutputStream z = new DeflaterOutputStream(compressed, deflater, 1 << 16)) {
            byte[] previous = new byte[stride];
            byte[] current = new byte[stride];
            byte[] filtered = new byte[stride + 1];
            for (int y = 0; y < height; y++) {
                boolean empty = true;
                int o = 0;
                for (int x = 0, i = y * width; x < width; x++, i++) {
                    int p = argb[i];
                    current[o++] = (byte) (p >>> 16);
                    current[o++] = (byte) (p >>> 8);
                    current[o++] = (byte) p;
                    if (withAlpha) {
                        current[o++] = (byte) (p >>> 24);
                        empty &= p == 0;
                    } else {
                        empty &= (p & 0xffffff) == 0;
                    }
                }
                if (empty) {
                    filtered[0] = 0;
                    System.arraycopy(current, 0, filtered, 1, stride);
                } else {
                    filtered[0] = 2;
                    for (int k = 0; k < stride; k++) {
                        filtered[k + 1] = (byte) (current[k] - previous[k]);
                    }
                }
                z.write(filtered);
                byte[] t = previous;
                previous = current;
                current = t;
            }
        } finally {
            deflater.end();
        }
        chunk(data, "IDAT", compressed.toByteArray());
        chunk(data, "IEND", new byte[0]);
        data.flush();
    }

    private static void chunk(DataOutputStream out, String type, byte[] body) throws IOException {
        byte[] t = type.getBytes(StandardCharsets.US_ASCII);
        out.writeInt(body.length);
        out.write(t);
        out.write(body);
        CRC32 crc = new CRC32();
        crc.update(t);
        crc.update(body);
        out.writeInt((int) crc.getValue());
    }
}
