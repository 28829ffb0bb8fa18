#!/usr/bin/env bash
# Power and false-positive rate of the per-run topology classifier on real runs (not part of
# ctest; results/classifier-power/summary.md holds its output and the commands). Makes the runs of
# tests/bench/classifier-power/{deep,shallow}.yaml (16 single runs each, 30 + 60 cycles, about 20
# CPU-minutes in all) under OUT-deep and OUT-shallow, then prints the tables of classifier_power.
# Usage: tests/bench/classifier_power.sh BUILD_DIR OUT [JOBS]
#   BUILD_DIR: the build folder (study, tests/classifier_power); OUT: a folder outside the
#   repository, e.g. ../runs/power; JOBS: parallel runs (default 2).
set -euo pipefail
if [ $# -lt 2 ]; then
    echo "usage: $0 BUILD_DIR OUT [JOBS]" >&2
    exit 2
fi
build=$1
out=$2
jobs=${3:-2}
src=$(cd "$(dirname "$0")/../.." && pwd)
for c in deep shallow; do
    nice -n 10 "$build/study" run "$src/tests/bench/classifier-power/$c.yaml" --out "$out-$c" \
        --jobs "$jobs" --quiet
done
nice -n 10 "$build/tests/classifier_power" "$out-deep" "$out-shallow"
