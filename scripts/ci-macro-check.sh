#!/usr/bin/env bash
# CI check of the headless macro route: simulates a folder of raw SIM files, reconstructs it with
# scripts/reconstruct-folder.ijm through scripts/run-macro.sh, and checks that every raw file has
# a name_SIM.tif at twice its width and height plus a name_SIM.json; then, when xvfb-run exists,
# reconstructs one file with scripts/reconstruct-one-file.ijm in plain ImageJ under Xvfb and checks
# it the same way. Exits non-zero otherwise.
#   scripts/ci-macro-check.sh        (LAGSIM_MVN_ARGS=-o to build offline)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export LAGSIM_BUILD_DIR="${LAGSIM_BUILD_DIR:-$root/target}"
build="$LAGSIM_BUILD_DIR"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
# Keep the run's ImageJ preferences out of the user's own.
export HOME="$work/home"
mkdir -p "$HOME" "$work/raw"

# shellcheck disable=SC2086
(cd "$root" && mvn -q ${LAGSIM_MVN_ARGS:-} -Dlagsim.buildDir="$build" -DskipTests package \
   && mvn -q ${LAGSIM_MVN_ARGS:-} -Dlagsim.buildDir="$build" dependency:copy-dependencies \
        -DoutputDirectory="$build/lib" -DincludeScope=test -DexcludeGroupIds=org.junit.jupiter,org.junit.platform,org.opentest4j,org.apiguardian)
export LAGSIM_SKIP_BUILD=1
jar="$(ls "$build"/LAG_SIM-*.jar | grep -v -- '-cli.jar' | head -1)"
cli="$(ls "$build"/LAG_SIM-*-cli.jar 2>/dev/null | head -1 || true)"

n=3
if [ -n "$cli" ] && unzip -l "$cli" 2>/dev/null | grep -q 'org/lagsim/cli/Main.class'; then
  for i in $(seq 1 $n); do
    java -jar "$cli" simulate --preset tirf100x --size 128 --frames 2 --seed "$i" --out "$work/sim$i" > /dev/null
    cp "$work/sim$i/raw.tif" "$work/raw/cells${i}_488.tif"
  done
else
  java -cp "$jar:$build/lib/*" "$root/scripts/SimulateFolder.java" "$work/raw" "$n"
fi

# The tirf100x preset's pattern is the TIRF-SIM grating of the 100X lens.
"$root/scripts/run-macro.sh" "$root/scripts/reconstruct-folder.ijm" "$work/raw,$work/out,100X oil TIRF,525,TIRF-SIM" | tee "$work/log.txt"

# Compare sizes with ImageJ itself (same launcher), printing one CHECK line per file.
cat > "$work/check.ijm" <<'IJM'
a = split(getArgument(), ",");
list = getFileList(a[0]);
for (i = 0; i < list.length; i++) {
  name = list[i];
  base = substring(name, 0, lastIndexOf(name, "."));
  open(a[0] + "/" + name); w = getWidth(); h = getHeight(); s = nSlices; close();
  out = a[1] + "/" + base + "_SIM.tif";
  if (!File.exists(out) || (a.length < 3 && !File.exists(a[1] + "/" + base + "_SIM.json"))) { print("CHECK FAIL " + name + ": result missing"); continue; }
  open(out); W = getWidth(); H = getHeight(); S = nSlices; close();
  if (W == 2 * w && H == 2 * h && S * 9 == s) print("CHECK OK " + name + " " + w + "x" + h + " -> " + W + "x" + H);
  else print("CHECK FAIL " + name + ": " + w + "x" + h + "x" + s + " -> " + W + "x" + H + "x" + S);
}
IJM
"$root/scripts/run-macro.sh" "$work/check.ijm" "$work/raw,$work/out" | tee "$work/check.txt"
expected=$n
# Plain ImageJ on a virtual display (no patcher), when xvfb-run is there: one file.
if command -v xvfb-run > /dev/null; then
  mkdir -p "$work/raw1"
  cp "$work/raw/cells1_488.tif" "$work/raw1/"
  LAGSIM_XVFB=1 LAGSIM_TIMEOUT=300 "$root/scripts/run-macro.sh" "$root/scripts/reconstruct-one-file.ijm" \
    "$work/raw1/cells1_488.tif,$work/out1,100X oil TIRF,525,TIRF-SIM" | tee -a "$work/log.txt"
  "$root/scripts/run-macro.sh" "$work/check.ijm" "$work/raw1,$work/out1,nojson" | tee -a "$work/check.txt"
  expected=$((n + 1))
else
  echo "ci-macro-check: xvfb-run not found, skipping the plain-ImageJ run (apt-get install -y xvfb)"
fi
ok=$(grep -c '^CHECK OK' "$work/check.txt" || true)
if [ "$ok" -ne "$expected" ] || grep -q '^CHECK FAIL' "$work/check.txt" || grep -q 'ERROR' "$work/log.txt"; then
  echo "ci-macro-check: FAILED ($ok of $expected results correct)" >&2
  exit 1
fi
echo "ci-macro-check: OK ($ok results at 2x size: $n in patched headless ImageJ, the rest in plain ImageJ under Xvfb)"
