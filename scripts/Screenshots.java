import ij.IJ;
import ij.ImageJ;
import ij.ImagePlus;
import ij.ImageStack;
import ij.WindowManager;
import ij.gui.GenericDialog;
import ij.process.ShortProcessor;
import org.lagsim.simulate.SimulatedStack;
import org.lagsim.simulate.SimulationSettings;
import org.lagsim.simulate.Simulator;

import javax.imageio.ImageIO;
import java.awt.Button;
import java.awt.EventQueue;
import java.awt.Frame;
import java.awt.Rectangle;
import java.awt.Robot;
import java.awt.TextField;
import java.awt.Window;
import java.awt.event.ActionEvent;
import java.awt.event.WindowEvent;
import java.io.File;

/**
 * Opens each LAG SIM dialog in plain ImageJ on a display (run under xvfb-run by
 * scripts/screenshots.sh), captures it with java.awt.Robot into OUT_FOLDER/*.png and closes it
 * (as the window's close box does, so nothing runs). The Parameter chooser is pressed three times
 * with different Wiener parameters to show a comparison.
 */
public class Screenshots {
    static File out;
    static Robot robot;

    public static void main(String[] args) throws Exception {
        out = new File(args[0]);
        out.mkdirs();
        robot = new Robot();
        new ImageJ();
        ImagePlus raw = raw("cells_100x_488.tif", 0.8, true);
        raw.show();
        IJ.wait(1000);

        run("org.lagsim.plugins.LagSimDialog");
        capture(waitFor("LAG SIM dialog"), "lag-sim-dialog.png", true);

        run("org.lagsim.plugins.ParameterChooser");
        GenericDialog chooser = (GenericDialog) waitFor("Parameter chooser");
        capture(chooser, "parameter-chooser.png", false);
        for (String w : new String[] {"0.01", "0.05", "0.3"}) {
            chooser = (GenericDialog) waitFor("Parameter chooser");
            // field 0 NA, 1 pixel size, 2 background, 3 Wiener parameter
            GenericDialog gd = chooser;
            // Press Test! on the event thread, as a click would; from main it deadlocks with the dialog.
            EventQueue.invokeLater(() -> {
                ((TextField) gd.getNumericFields().get(3)).setText(w);
                Button test = gd.getButtons()[0];
                gd.actionPerformed(new ActionEvent(test, ActionEvent.ACTION_PERFORMED, test.getLabel()));
            });
            IJ.wait(2500);
        }
        close(waitFor("Parameter chooser"));
        // The comparison as a labelled montage, saved as the image itself (sharper than a window grab).
        ImagePlus cmp = WindowManager.getImage("LAG SIM comparison");
        ImagePlus montage = new ij.plugin.MontageMaker().makeMontage2(cmp, 3, 1, 1.0, 1, 3, 1, 2, true);
        IJ.saveAs(montage, "PNG", new File(out, "parameter-chooser-comparison.png").getPath());
        System.out.println("wrote parameter-chooser-comparison.png");

        WindowManager.setTempCurrentImage(raw);
        IJ.runPlugIn(raw, "org.lagsim.plugins.FastWidefield", "");
        saveView("cells_100x_488_WF", "fast-widefield-result.png", 2);
        WindowManager.setTempCurrentImage(raw);
        IJ.runPlugIn(raw, "org.lagsim.plugins.FastLagSim", "");
        saveView("cells_100x_488_SIM", "fast-lag-sim-result.png", 1);

        ImagePlus unknown = raw("unnamed.tif", 0.8, false);
        unknown.show();
        IJ.wait(800);
        run("org.lagsim.plugins.FastLagSim");
        capture(waitFor("Fast LAG SIM"), "fast-lag-sim-question.png", true);

        ImagePlus low = raw("lowcontrast_100x_488.tif", 0.3, true);
        low.show();
        IJ.wait(800);
        run("org.lagsim.plugins.FastLagSim");
        capture(waitFor("Fast LAG SIM"), "low-modulation-confirmation.png", true);
        System.exit(0);
    }

    /** A 256 px raw SIM frame of the 100X lens in SIM mode, 3 slices (the middle one in focus). */
    static ImagePlus raw(String title, double modulation, boolean calibrated) {
        ImageStack st = new ImageStack(256, 256);
        for (int z = 0; z < 3; z++) {
            SimulationSettings.Builder b = SimulationSettings.preset("tirf100x").size(256).kFractionOfCutoff(0.78)
                    .modulation(modulation).peakPhotons(1500).seed(7);
            if (z != 1) b.outOfFocus(2.0);
            SimulatedStack s = Simulator.simulate(b.build());
            for (float[] p : s.rawPlanes()) {
                short[] px = new short[p.length];
                for (int i = 0; i < p.length; i++) px[i] = (short) Math.max(0, Math.min(65535, Math.round(p[i])));
                st.addSlice(null, new ShortProcessor(256, 256, px, null));
            }
        }
        ImagePlus imp = new ImagePlus(title, st);
        imp.setDimensions(1, 27, 1);
        if (calibrated) {
            imp.getCalibration().pixelWidth = 0.065;
            imp.getCalibration().pixelHeight = 0.065;
            imp.getCalibration().setUnit("um");
        }
        return imp;
    }

    static void run(String cls) {
        ImagePlus imp = WindowManager.getCurrentImage();
        Thread t = new Thread(() -> {
            WindowManager.setTempCurrentImage(imp);
            IJ.runPlugIn(cls, "");
        }, "screenshot-" + cls);
        t.setDaemon(true);
        t.start();
    }

    static Window waitFor(String title) {
        for (int i = 0; i < 200; i++) {
            for (Window w : Window.getWindows()) {
                String t = w instanceof java.awt.Dialog ? ((java.awt.Dialog) w).getTitle() : w instanceof Frame ? ((Frame) w).getTitle() : "";
                if (w.isShowing() && title.equals(t) && !(w instanceof ij.gui.ImageWindow)) return w;
            }
            IJ.wait(100);
        }
        throw new IllegalStateException("no window titled " + title + " appeared");
    }

    /** Saves the displayed (slice 2, in focus) view of a result, enlarged by an integer zoom, as PNG. */
    static void saveView(String title, String name, int zoom) {
        ImagePlus imp = null;
        for (int i = 0; i < 100 && imp == null; i++) {
            imp = WindowManager.getImage(title);
            IJ.wait(100);
        }
        if (imp == null) throw new IllegalStateException("no result titled " + title);
        imp.setPosition(1, 2, 1);
        imp.resetDisplayRange();
        ImagePlus view = new ImagePlus(title, imp.getProcessor().duplicate().convertToByteProcessor(true).resize(imp.getWidth() * zoom, imp.getHeight() * zoom, false));
        IJ.saveAs(view, "PNG", new File(out, name).getPath());
        System.out.println("wrote " + name);
    }

    static void capture(Window w, String name, boolean closeAfter) throws Exception {
        EventQueue.invokeAndWait(w::toFront);
        // Without a window manager a window is placed and painted a little after it shows.
        Rectangle r = null;
        for (int i = 0; i < 20; i++) {
            IJ.wait(300);
            Rectangle now = new Rectangle(w.getLocationOnScreen(), w.getSize());
            if (now.equals(r) && i > 3) break;
            r = now;
        }
        ImageIO.write(robot.createScreenCapture(r), "png", new File(out, name));
        System.out.println("wrote " + new File(out, name) + " (" + r.width + "x" + r.height + ")");
        if (closeAfter) close(w);
    }

    /** As the close box: GenericDialog and message boxes treat it as Cancel. */
    static void close(Window w) {
        EventQueue.invokeLater(() -> w.dispatchEvent(new WindowEvent(w, WindowEvent.WINDOW_CLOSING)));
        IJ.wait(500);
    }
}
