import org.lagsim.ij.TiffIO;
import org.lagsim.simulate.SimulatedStack;
import org.lagsim.simulate.SimulationSettings;
import org.lagsim.simulate.Simulator;

import java.io.File;

/**
 * Writes N small raw SIM time series (tirf100x preset, 128 px, 2 frames) into a folder, named
 * cellsI_488.tif, for scripts/ci-macro-check.sh when the jar has no command-line simulate.
 * Run with the plugin jar and its dependencies on the class path:
 *   java -cp 'target/LAG_SIM-0.1.0.jar:target/lib/*' scripts/SimulateFolder.java OUT_FOLDER N
 */
public class SimulateFolder {
    public static void main(String[] args) throws Exception {
        File dir = new File(args[0]);
        int n = Integer.parseInt(args[1]);
        if (!dir.isDirectory() && !dir.mkdirs()) throw new IllegalStateException("cannot create " + dir);
        for (int i = 1; i <= n; i++) {
            SimulationSettings s = SimulationSettings.preset("tirf100x").size(128).frames(2).seed(i).build();
            SimulatedStack st = Simulator.simulate(s);
            TiffIO.writeUint16(new File(dir, "cells" + i + "_488.tif"), st.rawPlanes(), s.width(), s.height(), s.pixelNm());
        }
    }
}
