package org.lagsim.ij;

import ij.ImagePlus;
import org.lagsim.fpb.FpbExporter;
import org.lagsim.fpb.FpbSettings;

import java.io.IOException;

/** Exports an ImagePlus as an FPBioimage folder: the displayed volume, resampled, then the core exporter. */
public final class FpbImageExport {

    private FpbImageExport() {
    }

    public static FpbExporter.Result export(ImagePlus imp, FpbSettings settings) throws IOException {
        if (imp == null) {
            throw new IllegalArgumentException("No image is open: open a Z stack first.");
        }
        DisplayedVolume shown = DisplayedVolume.of(imp, settings.timePoint(), settings.sizeLimit());
        return FpbExporter.export(settings.alpha() ? shown.volume().withBrightestAsAlpha() : shown.volume(),
            shown.voxelSize(), settings);
    }

    /** The log line describing what {@link #export} takes from the image. */
    public static String describe(ImagePlus imp, FpbSettings settings) {
        return DisplayedVolume.of(imp, settings.timePoint(), settings.sizeLimit()).description();
    }
}
