package org.lagsim.plugins;

import ij.IJ;
import ij.ImagePlus;
import ij.Macro;
import ij.WindowManager;
import ij.io.DirectoryChooser;
import ij.plugin.PlugIn;
import org.lagsim.batch.FolderBatch;
import org.lagsim.estimate.NoPatternFoundException;
import org.lagsim.ij.CommandDialog;
import org.lagsim.ij.FolderReconstruction;
import org.lagsim.ij.IjProgress;
import org.lagsim.ij.IjReconstruction;
import org.lagsim.ij.LagSimSettings;

import java.io.IOException;
import java.nio.file.Path;
import java.nio.file.Paths;

/**
 * Plugins > LAG SIM > LAG SIM dialog: the full reconstruction with every setting, of the active
 * hyperstack (channels, z, t) or, with batch ticked, of every raw TIFF in a folder into an output
 * folder (name_SIM.tif and name_SIM.json each, streamed frame by frame; earlier results replaced
 * with a log line or, with keep existing, kept). Defaults are the last used settings, including
 * those tested in the Parameter chooser. When an image holds no illumination pattern it asks
 * whether to show the widefield image instead (ticking widefield_fallback answers yes in advance,
 * as macros must); batch runs write name_WF.tif for such files and list them in the summary.
 */
public final class LagSimDialog implements PlugIn {
    static final String COMMAND = "LAG SIM dialog";

    @Override
    public void run(String arg) {
        Commands.guarded(COMMAND, () -> {
            ImagePlus imp = WindowManager.getCurrentImage();
            LagSimSettings s = LagSimSettings.load();
            CommandDialog d = new CommandDialog(COMMAND);
            SettingsFields.addOptics(d, s, imp == null ? null : IjReconstruction.emissionsFromName(imp));
            SettingsFields.addFilters(d, s.filters);
            SettingsFields.addSectioning(d, s);
            d.number("Estimation_slice (0 = sharpest)", s.estimationSlice, 0, "");
            d.number("Estimation_frame (0 = first)", s.estimationFrame, 0, "");
            d.checkbox("Widefield_fallback (show the widefield image when no pattern is found)", false);
            // A macro gets no alignment it did not ask for: a file from another session would shift its channels silently.
            d.string("Alignment (alignment.json to apply; empty = none)", CommandDialog.isHeadless() || Macro.getOptions() != null ? "" : s.alignment);
            d.checkbox("Batch (reconstruct every raw TIFF in a folder)", false);
            d.string("Input folder (batch)", s.inputFolder);
            d.string("Output folder (batch; empty = input folder name + _SIM)", s.outputFolder);
            d.checkbox("Keep existing results (batch; otherwise earlier results are replaced)", false);
            d.checkbox("Check pictures (batch: the SIM check's PNGs and page beside each name_check.json)", false);
            if (!d.show()) return;
            SettingsFields.readOptics(d, s);
            s.filters = SettingsFields.readFilters(d);
            s.sectioning = SettingsFields.readSectioning(d);
            s.estimationSlice = (int) d.nextNumber();
            s.estimationFrame = (int) d.nextNumber();
            boolean fallback = d.nextBoolean();
            s.alignment = d.nextString();
            boolean batch = d.nextBoolean();
            String input = d.nextString(), output = d.nextString();
            boolean keepExisting = d.nextBoolean(), checkPictures = d.nextBoolean();
            IjProgress progress = new IjProgress(COMMAND);
            if (batch) {
                runBatch(s, input, output, keepExisting, checkPictures, progress);
                return;
            }
            if (imp == null)
                throw new IllegalArgumentException("no image is open: open a raw SIM stack, or tick batch and give an input folder");
            s.save();
            IjReconstruction.Outcome o;
            try {
                o = IjReconstruction.reconstruct(imp, s, false, null, false, Commands.gate(COMMAND, true), progress, progress);
            } catch (NoPatternFoundException e) {
                if (!fallback && !askForWidefield(e.getMessage())) throw e;
                Commands.noPattern(COMMAND, e.getMessage(), "Showing the widefield image instead.");
                IjReconstruction.widefield(imp, e.getMessage()).show();
                return;
            }
            o.image.show();
            IJ.log(COMMAND + ": done, " + o.result.warnings().size() + " warning(s); the parameters are in Image > Show Info");
        });
    }

    /** In the GUI asks whether to show the widefield image; macros and headless runs decide by widefield_fallback alone. */
    private static boolean askForWidefield(String message) {
        if (CommandDialog.isHeadless() || Macro.getOptions() != null) return false;
        return IJ.showMessageWithCancel(COMMAND, Commands.wrap(message) + "\n\nShow the widefield image instead (OK) or stop (Cancel)?");
    }

    static void runBatch(LagSimSettings s, String input, String output, boolean keepExisting, boolean checkPictures, IjProgress progress) throws IOException {
        boolean interactive = !CommandDialog.isHeadless() && Macro.getOptions() == null;
        if (input.isEmpty() && interactive) {
            String dir = new DirectoryChooser("LAG SIM batch: folder of raw SIM TIFFs").getDirectory();
            if (dir == null) return;
            input = dir;
        }
        if (input.isEmpty()) throw new IllegalArgumentException("batch needs input=[folder of raw SIM TIFFs]");
        Path in = Paths.get(input).toAbsolutePath().normalize();
        if (output.isEmpty() && interactive) {
            String dir = new DirectoryChooser("LAG SIM batch: output folder (not the input folder)").getDirectory();
            if (dir == null) return;
            output = dir;
        }
        Path out = output.isEmpty() ? defaultOutput(in) : Paths.get(output).toAbsolutePath().normalize();
        s.inputFolder = in.toString();
        s.outputFolder = output;
        s.save();
        FolderBatch.Report r = FolderReconstruction.run(in, out, s, keepExisting, checkPictures, progress);
        if (!r.failures().isEmpty() && interactive) IJ.showMessage(COMMAND, r.summary());
    }

    /** The folder beside the input named after it with "_SIM": results never go among the raw files. */
    static Path defaultOutput(Path in) {
        Path name = in.getFileName();
        return in.resolveSibling((name == null ? "raw" : name.toString()) + "_SIM");
    }
}
