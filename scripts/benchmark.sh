#!/usr/bin/env bash
# Builds the command-line jar and times estimation and reconstruction on simulated time series.
# Any options are passed to the benchmark, e.g.: scripts/benchmark.sh --sizes 512 --reps 9 --filter rl-wiener
# LAGSIM_BUILD_DIR chooses the Maven build folder (default: target).
set -euo pipefail
cd "$(dirname "$0")/.."
build="${LAGSIM_BUILD_DIR:-target}"
mvn -q -DskipTests -Dlagsim.buildDir="$build" package
# A large fixed heap keeps garbage-collector resizing out of the timings (1024 px series need about 1 GB).
exec java -Xms3g -Xmx3g -Djava.awt.headless=true -jar "$build/LAG_SIM-0.1.0-cli.jar" benchmark "$@"
