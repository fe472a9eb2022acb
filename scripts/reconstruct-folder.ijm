// Reconstructs every raw SIM TIFF of a folder into an output folder (name_SIM.tif + name_SIM.json);
// a file that fails is reported at the end and the others are still done.
// Headless: scripts/run-macro.sh scripts/reconstruct-folder.ijm "INPUT_FOLDER,OUTPUT_FOLDER[,LENS[,EMISSION[,SLM]]]"
//   LENS: 60X water | 100X oil TIRF (default) ; EMISSION: nm used when a file name has no laser
//   line such as _488 (default 525) ; SLM: SIM (default) | TIRF-SIM
arg = getArgument();
if (arg == "") arg = getString("input folder,output folder[,lens[,emission[,slm]]]", "");
a = split(arg, ",");
if (a.length < 2) exit("give INPUT_FOLDER,OUTPUT_FOLDER (and optionally lens, emission, SLM mode)");
lens = "100X oil TIRF"; if (a.length > 2) lens = a[2];
emission = "525"; if (a.length > 3) emission = replace(a[3], ";", ",");
slm = "SIM"; if (a.length > 4) slm = a[4];
run("LAG SIM dialog", "lens=[" + lens + "] slm=" + slm + " emission=" + emission + " raw=[phases fastest] filter=[Wiener out] "
    + "wiener=0.05 apodisation_cutoff=2 apodisation_strength=1 estimation_slice=0 estimation_frame=0 background=-1 "
    + "batch input=[" + a[0] + "] output=[" + a[1] + "]");
