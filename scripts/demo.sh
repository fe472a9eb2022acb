#!/usr/bin/env bash
# The main job on an embedded default, on a fresh machine with Java 8+ and Maven: build the jar,
# simulate a 256 px TIRF-SIM stack (100X lens, 488 nm line), reconstruct it headless, write the
# widefield image, and say where the results are. LAGSIM_BUILD_DIR chooses the build folder.
set -euo pipefail
cd "$(dirname "$0")/.."
build="${LAGSIM_BUILD_DIR:-target}"
out="${1:-demo-output}"
jar="$build/LAG_SIM-0.1.0-cli.jar"

echo "== building $jar"
mvn -q -DskipTests -Dlagsim.buildDir="$build" package
run() { java -Djava.awt.headless=true -jar "$jar" "$@"; }

echo "== simulating a tirf100x stack (256 x 256 px, 9 raw images) into $out/"
run simulate --preset tirf100x --size 256 --out "$out"

echo "== reconstructing (parameters estimated from the data, pixel size from the TIFF calibration)"
run reconstruct --input "$out/raw.tif" --output "$out/sim.tif" --na 1.49 --emission 525 \
    --params-out "$out/params-estimated.json"

echo "== widefield for comparison"
run widefield --input "$out/raw.tif" --output "$out/widefield.tif"

cat <<MSG

Results in $out/:
  raw.tif                 simulated raw data (9 planes: 3 angles x 3 phases, 16-bit)
  truth.tif               the simulated object on the 2x grid
  params.json             true illumination parameters
  params-estimated.json   parameters estimated from raw.tif (compare with params.json)
  sim.tif                 SIM reconstruction, 512 x 512 px, 32.5 nm pixels
  widefield.tif           sum of the 9 raw images, 65 nm pixels
Open them in Fiji (File > Open) to compare.
MSG
