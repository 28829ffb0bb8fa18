#!/usr/bin/env bash
# Cost of schedule.checkpoint_every on the paper scene (docs/studies.md, "Checkpoints"): the
# paper scene with 2 + 10 cycles, run REPS times each with checkpoint_every = 0 and = 1 (the
# dearest setting: a checkpoint after every cycle but the last), alternating, in one session.
# Prints per run the CPU seconds (user + sys, GNU time), the wall seconds, and what `study run`
# reports of its checkpoints (count, size, seconds spent writing them: serialising, writing,
# fsync); then the medians. Not in ctest.
#
# usage: tests/bench/checkpoint_cost.sh [STUDY] [REPS] [WORKDIR]   (from the repository root)
set -euo pipefail
study="${1:-build/study}"
reps="${2:-3}"
work="${3:-$(mktemp -d /tmp/gs_ckptcost.XXXXXX)}"
scene=studies/scenes/paper.yaml
[[ -f $scene ]] || { echo "checkpoint_cost.sh: run from the repository root" >&2; exit 2; }
[[ -x /usr/bin/time ]] || { echo "checkpoint_cost.sh: needs GNU time (/usr/bin/time)" >&2; exit 2; }
mkdir -p "$work"
sed -e 's/^  transient_cycles: .*/  transient_cycles: 2/; s/^  averaged_cycles: .*/  averaged_cycles: 10/' \
    "$scene" >"$work/paper12.yaml"
median() { sort -g | awk '{a[NR] = $1} END {print (NR % 2) ? a[(NR + 1) / 2] : (a[NR / 2] + a[NR / 2 + 1]) / 2}'; }
: >"$work/cpu0"; : >"$work/cpu1"; : >"$work/wall0"; : >"$work/wall1"; : >"$work/ck1"
for r in $(seq 1 "$reps"); do
    for every in 0 1; do
        out="$work/run-$every-$r"
        rm -rf "$out"
        /usr/bin/time -f "%U %S %e" -o "$work/time" "$study" run "$work/paper12.yaml" --quiet \
            --set "schedule.checkpoint_every=$every" --out "$out" >"$work/log" 2>&1
        read -r u s e <"$work/time"
        cpu=$(awk -v u="$u" -v s="$s" 'BEGIN {print u + s}')
        echo "$cpu" >>"$work/cpu$every"
        echo "$e" >>"$work/wall$every"
        ck=$(grep -o '[0-9]* checkpoints of [0-9.]* MB written in [0-9.]* s' "$work/log" || true)
        [[ -z $ck ]] || echo "$ck" | awk '{print $8}' >>"$work/ck1"
        echo "checkpoint_every=$every rep $r: cpu $cpu s, wall $e s${ck:+, $ck}"
    done
done
echo "medians over $reps runs each:"
echo "  checkpoint_every=0: cpu $(median <"$work/cpu0") s, wall $(median <"$work/wall0") s"
echo "  checkpoint_every=1: cpu $(median <"$work/cpu1") s, wall $(median <"$work/wall1") s," \
    "writing the 11 checkpoints $(median <"$work/ck1") s"
