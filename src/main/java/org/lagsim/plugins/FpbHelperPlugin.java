package org.lagsim.plugins;

import ij.IJ;
import ij.ImagePlus;
import ij.macro.Interpreter;
import ij.WindowManager;
import ij.plugin.PlugIn;
import org.lagsim.batch.Cancellation;
import org.lagsim.fpb.FpbExporter;
import org.lagsim.fpb.FpbSettings;
import org.lagsim.ij.FpbDialog;
import org.lagsim.ij.FpbImageExport;
import org.lagsim.ij.IjProgress;

import java.awt.GraphicsEnvironment;
import java.io.IOException;

/**
 * Plugins > LAG SIM > FPBioimage Helper: exports the active 3D image as texture atlases, jsonInfo.json and a
 * web page that views it in 3D. Scripts can call {@link #export} directly with settings of their own.
 */
public class FpbHelperPlugin implements PlugIn {

    @Override
    public void run(String arg) {
        // Anything else (a missing jar, out of memory in a long 4D export) becomes a message in Commands.guarded.
        Commands.guarded(FpbDialog.TITLE, () -> {
            ImagePlus imp = WindowManager.getCurrentImage();
            if (imp == null) {
                fail("No image is open: open or create a Z stack, then run " + FpbDialog.TITLE + " again.");
                return;
            }
            try {
                FpbSettings settings = FpbDialog.ask(imp);
                if (settings == null) {
                    return;
                }
                IJ.log(settings.toString());
                IjProgress progress = new IjProgress(FpbDialog.TITLE);
                FpbExporter.Result r = FpbImageExport.export(imp, settings, progress, progress);
                IJ.showStatus(FpbDialog.TITLE + ": done in " + r.millis() + " ms");
                for (String note : r.notes()) {
                    IJ.log(note);
                }
                IJ.log(String.format("Wrote %s (%s%s) in %d ms. Open it through a web server, e.g. 'python3 -m http.server' in %s.",
                    r.indexPage(), r.layout(), r.timePoints() > 1 ? ", " + r.timePoints() + " time points" : "", r.millis(),
                    r.folder().getParent()));
            } catch (Cancellation.CancelledException e) {
                IJ.showProgress(1.0);
                IJ.log(FpbDialog.TITLE + ": cancelled; nothing was written.");
                IJ.showStatus(FpbDialog.TITLE + ": cancelled");
            } catch (IllegalArgumentException | IOException e) {
                fail(e.getMessage());
            }
        });
    }

    /** Exports {@code imp} with {@code settings}; no dialog, no ImageJ initialisation needed. */
    public static FpbExporter.Result export(ImagePlus imp, FpbSettings settings) throws IOException {
        return FpbImageExport.export(imp, settings);
    }

    /** The settings a macro call with {@code options} uses for {@code imp}. */
    public static FpbSettings settingsFromMacro(String options, ImagePlus imp) {
        return FpbDialog.fromMacroOptions(options, imp);
    }

    private static void fail(String message) {
        if (GraphicsEnvironment.isHeadless()) {
            IJ.log(FpbDialog.TITLE + ": ERROR: " + message);
            // Without a window nobody sees the message in time, so a batch macro must stop here, not carry on.
            Interpreter macro = Interpreter.getInstance();
            if (macro != null) {
                macro.abortMacro();
            }
        } else {
            IJ.error(FpbDialog.TITLE, message);
        }
    }
}
