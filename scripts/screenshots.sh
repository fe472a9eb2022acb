#!/usr/bin/env bash
# Takes the user guide's screenshots of every LAG SIM dialog and a Parameter chooser comparison in
# plain ImageJ on a virtual display (xvfb-run), into docs/images/*.png.
#   scripts/screenshots.sh     (needs xvfb-run: apt-get install -y xvfb; LAGSIM_MVN_ARGS=-o builds offline,
#   LAGSIM_SKIP_BUILD=1 reuses the last build)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${LAGSIM_BUILD_DIR:-$root/target}"
command -v xvfb-run > /dev/null || { echo "$0: xvfb-run is missing: apt-get install -y xvfb" >&2; exit 2; }
if [ -z "${LAGSIM_SKIP_BUILD:-}" ]; then
# shellcheck disable=SC2086
(cd "$root" && mvn -q ${LAGSIM_MVN_ARGS:-} -Dlagsim.buildDir="$build" -DskipTests package \
   && mvn -q ${LAGSIM_MVN_ARGS:-} -Dlagsim.buildDir="$build" dependency:copy-dependencies \
        -DoutputDirectory="$build/lib" -DincludeScope=runtime)
fi
jar="$(ls "$build"/LAG_SIM-*.jar | grep -v -- '-cli.jar' | head -1)"
home="$(mktemp -d)"
trap 'rm -rf "$home"' EXIT
# A fresh HOME: default settings in the dialogs, and the user's own preferences stay untouched; an
# empty plugins folder there, because the commands are started by class name.
# Any dialog left open would hang a plain ImageJ forever: hence the timeout.
mkdir -p "$home/plugins"
cd "$home"
HOME="$home" timeout 300 xvfb-run -a -s "-screen 0 1600x1200x24" \
  java -Duser.home="$home" -Dplugins.dir="$home" -cp "$jar:$build/lib/*" "$root/scripts/Screenshots.java" "$root/docs/images"
