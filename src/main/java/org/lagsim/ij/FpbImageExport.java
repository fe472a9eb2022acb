package org.lagsim.ij;

import ij.ImagePlus;
import org.lagsim.fpb.FpbExporter;
import org.lagsim.fpb.FpbSettings;

import java.io.IOException;
import java.util.function.Consumer;

/** Exports an ImagePlus as an FPBioimage folder: the displayed volume, resampled, then the core exporter. */
public final class FpbImageExport {

    private FpbImageExport() {
    }

    public static FpbExporter.Result export(ImagePlus imp, FpbSettings settings) throws IOException {
        return export(imp, settings, line -> { });
    }

    /** As {@link #export(ImagePlus, FpbSettings)}, telling {@code log} what was taken from the image. */
    public static FpbExporter.Result export(ImagePlus imp, FpbSettings settings, Consumer<String> log) throws IOException {
        if (imp == null) {
            throw new IllegalArgumentException("No image is open: open a Z stack first.");
        }
        DisplayedVolume shown = DisplayedVolume.of(imp, settings.timePoint(), settings.sizeLimit());
        log.accept(shown.description());
        return FpbExporter.export(settings.alpha() ? shown.volume().withBrightestAsAlpha() : shown.volume(),
            shown.voxelSize(), settings);
    }
}
