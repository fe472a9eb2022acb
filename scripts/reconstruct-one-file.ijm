// Reconstructs one raw SIM stack with the LAG SIM dialog's settings and saves the result.
// Headless: scripts/run-macro.sh scripts/reconstruct-one-file.ijm "RAW.tif,OUTPUT_FOLDER[,LENS[,EMISSION[,SLM]]]"
//   LENS: 60X water | 100X oil TIRF (default) ; EMISSION: nm, e.g. 525 or 525;600 (default: from the
//   file name, _488 -> 525) ; SLM: SIM (default) | TIRF-SIM
// In Fiji: Plugins > Macros > Run..., then give the argument in the dialog below.
arg = getArgument();
if (arg == "") arg = getString("raw file,output folder[,lens[,emission[,slm]]]", "");
a = split(arg, ",");
if (a.length < 2) exit("give RAW.tif,OUTPUT_FOLDER (and optionally lens, emission, SLM mode)");
lens = "100X oil TIRF"; if (a.length > 2) lens = a[2];
slm = "SIM"; if (a.length > 4) slm = a[4];
open(a[0]);
raw = getTitle();
emission = "";
if (a.length > 3) emission = " emission=" + replace(a[3], ";", ",");
// Every key is listed in docs/macro-reference.md; keys left out keep their last-used values.
run("LAG SIM dialog", "lens=[" + lens + "] slm=" + slm + emission + " raw=[phases fastest] filter=[Wiener out] wiener=0.05 "
    + "apodisation_cutoff=2 apodisation_strength=1 estimation_slice=0 estimation_frame=0 background=-1");
if (getTitle() == raw) exit("LAG SIM reconstruction failed: see the log above");
File.makeDirectory(a[1]);
saveAs("Tiff", a[1] + File.separator + getTitle());
print("saved " + a[1] + File.separator + getTitle());
