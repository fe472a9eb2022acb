package org.lagsim.plugins;

import ij.IJ;
import ij.ImagePlus;
import ij.WindowManager;
import ij.plugin.PlugIn;
import org.lagsim.batch.SafeOutput;
import org.lagsim.check.ChannelCheck;
import org.lagsim.check.CheckFiles;
import org.lagsim.ij.CommandDialog;
import org.lagsim.ij.IjCheck;
import org.lagsim.ij.IjReconstruction;
import org.lagsim.ij.LagSimSettings;
import org.lagsim.layout.FileNameConventions;

import java.io.File;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * Plugins > LAG SIM > SIM check (every check of the active raw image and, when one is chosen, of
 * its reconstruction, with the verdict) and Plugins > LAG SIM > Checks > one command per check.
 * The plugins.config argument names the check; the options are the same for all, macro-recordable.
 */
public final class SimCheckPlugin implements PlugIn {
    static final String NONE = "none";

    /** The commands, by plugins.config argument. */
    enum Check {
        ALL("all", "SIM check", false), INTENSITY("intensity", "Raw intensity profile", false), MOTION("motion", "Motion and illumination variation", false),
        FOURIER("fourier", "Raw Fourier projections", false), MCNR("mcnr", "Modulation contrast (MCNR)", false),
        HISTOGRAM("histogram", "Reconstructed intensity histogram", true), FOURIER_PLOT("fourierplot", "Reconstructed Fourier plot", true),
        MC_MAP("mcmap", "Modulation contrast map", true);

        final String arg, command;
        final boolean needsResult;

        Check(String arg, String command, boolean needsResult) {
            this.arg = arg;
            this.command = command;
            this.needsResult = needsResult;
        }

        static Check of(String arg) {
            for (Check c : values()) if (c.arg.equals(arg == null || arg.isEmpty() ? "all" : arg)) return c;
            throw new IllegalArgumentException("unknown SIM check '" + arg + "'");
        }
    }

    @Override
    public void run(String arg) {
        Check check = Check.of(arg);
        Commands.guarded(check.command, () -> {
            ImagePlus raw = Commands.activeImage(null, check.command);
            LagSimSettings s = LagSimSettings.load();
            List<String> titles = new ArrayList<>();
            titles.add(NONE);
            int[] ids = WindowManager.getIDList();
            if (ids != null)
                for (int id : ids) {
                    ImagePlus i = WindowManager.getImage(id);
                    if (i != null && i != raw) titles.add(i.getTitle());
                }
            String guess = IjReconstruction.resultTitle(raw);
            CommandDialog d = new CommandDialog(check.command);
            d.choice("Reconstruction" + (check.needsResult ? "" : " (optional)"), titles.toArray(new String[0]), titles.contains(guess) ? guess : NONE);
            SettingsFields.addOptics(d, s, IjReconstruction.emissionsFromName(raw));
            d.string("Save_to folder (check.json, pictures, page; empty = do not save)", "");
            if (!d.show()) return;
            String rt = d.nextChoice();
            SettingsFields.readOptics(d, s);
            String folder = d.nextString().trim();
            ImagePlus recon = rt.equals(NONE) ? null : WindowManager.getImage(rt);
            if (!rt.equals(NONE) && recon == null) throw new IllegalArgumentException("no open image is called '" + rt + "': open the reconstruction first");
            if (check.needsResult && recon == null)
                throw new IllegalArgumentException(check.command + " needs the reconstruction of '" + raw.getTitle() + "': open it and choose it as Reconstruction");
            s.save();
            IJ.showStatus(check.command + "...");
            List<ChannelCheck> checks = IjCheck.run(raw, s, recon);
            show(check, checks, IjCheck.prefix(raw));
            if (!folder.isEmpty()) {
                List<java.nio.file.Path> files = CheckFiles.write(new SafeOutput(new File(folder).toPath(), IjCheck.files(raw, recon), true),
                        FileNameConventions.baseName(raw.getTitle()) + "_", checks, IjReconstruction.fileName(raw), true);
                IJ.log(check.command + ": wrote " + files.size() + " files to " + folder);
            }
        });
    }

    private static void show(Check check, List<ChannelCheck> checks, String prefix) {
        for (ChannelCheck c : checks) {
            String p = prefix + "c" + c.channel() + "_";
            switch (check) {
                case INTENSITY: IjCheck.plot(c.intensity().plot(c.channel()), p).show(); break;
                case MOTION: IjCheck.image(c.motion().picture(), p).show(); break;
                case FOURIER: IjCheck.image(c.fourierProjections(), p).show(); break;
                case MCNR:
                    IjCheck.image(c.mcnrPicture(), p).show();
                    IjCheck.mcnrMap(c, p).show();
                    break;
                case HISTOGRAM: IjCheck.plot(c.recon().histogram(), p).show(); break;
                case FOURIER_PLOT:
                    IjCheck.image(c.recon().fourierPlot(), p).show();
                    IjCheck.plot(c.recon().radialProfile(), p).show();
                    break;
                case MC_MAP: IjCheck.image(c.modulationContrastMap(), p).show(); break;
                default:
                    for (org.lagsim.check.PlotData d : c.plots()) IjCheck.plot(d, p).show();
                    IjCheck.image(c.motion().picture(), p).show();
                    IjCheck.image(c.fourierProjections(), p).show();
                    IjCheck.image(c.mcnrPicture(), p).show();
                    if (c.recon() != null) {
                        IjCheck.image(c.recon().fourierPlot(), p).show();
                        IjCheck.image(c.modulationContrastMap(), p).show();
                    }
            }
            IJ.log(String.format(Locale.ROOT, "%s: channel %d: %s%s", check.command, c.channel(), c.verdict().level().label(),
                    c.verdict().reasons().isEmpty() ? "" : " (" + String.join("; ", c.verdict().reasons()) + ")"));
            for (String line : c.verdict().information()) IJ.log(check.command + ": channel " + c.channel() + ": " + line);
        }
        IjCheck.table(checks).show("SIM check");
    }
}
