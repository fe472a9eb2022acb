package org.lagsim.plugins;

import ij.ImagePlus;
import ij.plugin.PlugIn;
import org.lagsim.ij.IjReconstruction;
import org.lagsim.ij.MacroOptions;
import org.lagsim.ij.ResultImages;
import org.lagsim.ij.SimImages;
import org.lagsim.layout.FileNameConventions;
import org.lagsim.layout.RawLayout;
import org.lagsim.layout.RawOrder;
import org.lagsim.recon.Widefield;

import java.util.Collections;

/**
 * Plugins > LAG SIM > Fast widefield: the sum of the 9 raw planes of every SIM frame (every
 * channel, slice and frame) as a new calibrated hyperstack; no questions. The sum does not depend
 * on the raw order.
 */
public final class FastWidefield implements PlugIn {
    static final String COMMAND = "Fast widefield";

    @Override
    public void run(String arg) {
        Commands.guarded(COMMAND, () -> {
            ImagePlus imp = Commands.activeImage(null, COMMAND);
            MacroOptions m = MacroOptions.current();
            if (m != null) m.checkKnown(COMMAND, Collections.<String>emptySet());
            widefield(imp).show();
        });
    }

    /** The widefield hyperstack of a raw SIM image. */
    public static ImagePlus widefield(ImagePlus raw) {
        SimImages src = SimImages.of(raw, RawOrder.PHASES_FASTEST, null);
        RawLayout l = src.layout();
        float[][] out = new float[l.simFrameCount()][];
        for (int t = 0; t < l.frames(); t++)
            for (int z = 0; z < l.slices(); z++)
                for (int c = 0; c < l.channels(); c++) out[l.resultIndex(c, z, t)] = Widefield.sum(src.frame(c, z, t));
        String info = "LAG SIM fast widefield: the sum of the " + l.planesPerFrame() + " raw planes of each SIM frame\nSource: "
                + IjReconstruction.fileName(raw) + "\nRaw layout: " + l + "\n";
        return ResultImages.hyperstack(FileNameConventions.baseName(raw.getTitle()) + "_WF", raw, l, out, src.width(), src.height(), 1, info);
    }
}
