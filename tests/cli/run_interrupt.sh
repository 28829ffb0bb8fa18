#!/usr/bin/env bash
# cli.run_interrupt_and_stale (tests/cli/CMakeLists.txt), from the repository root:
# run_interrupt.sh STUDY SCRATCH. Single scene runs (small.yaml, about 0.5 s each): an interrupted
# run says so and keeps run.failed.h5; a success removes a stale failed file of the same scene; the
# run file's scene text has shortest decimals and its datasets units; `study analyze` reads a
# folder of run folders and writes the wall flow with warnings.
set -u
study=$1
w=$2
rm -rf "$w"
mkdir -p "$w"
fail() {
    echo "FAIL: $*"
    exit 1
}

# 1. Interrupted: SIGINT stops the run at its next cycle, exit 128 + 2, data in run.failed.h5.
"$study" run scenes/small.yaml --set schedule.averaged_cycles=5000 --out "$w/int" --quiet \
    >"$w/int.log" 2>&1 &
pid=$!
sleep 2
kill -INT "$pid"
wait "$pid"
rc=$?
[[ $rc == 130 ]] || fail "interrupted run: exit $rc, expected 130: $(cat "$w/int.log")"
grep -Eq "interrupted by signal 2 at t = [0-9.]+ s \((settle|shake), cycle [0-9]+ of 5003\)" \
    "$w/int.log" || fail "no interruption message: $(cat "$w/int.log")"
grep -q "partial results kept in $w/int/run.failed.h5" "$w/int.log" || fail "no partial note"
[[ -f $w/int/run.failed.h5 && ! -f $w/int/run.h5 ]] || fail "expected run.failed.h5 only"

# 2. A stale failed file of the same scene is removed when the scene succeeds.
"$study" run scenes/small.yaml --set material.gamma_n=700 --out "$w/same" --quiet >/dev/null ||
    fail "run same"
cp "$w/same/run.h5" "$w/same/run.failed.h5"
out=$("$study" run scenes/small.yaml --set material.gamma_n=700 --out "$w/same" --quiet 2>&1) ||
    fail "rerun same: $out"
grep -q "removed $w/same/run.failed.h5" <<<"$out" || fail "no removal message: $out"
[[ ! -f $w/same/run.failed.h5 ]] || fail "stale run.failed.h5 left beside run.h5"

# 3. Scene text in shortest round-trip decimals; unit attributes on the final state.
scene=$(h5dump -d /parameters/scene "$w/same/run.h5")
grep -q "min: 0.6" <<<"$scene" || fail "scene text lacks 'min: 0.6': $scene"
grep -q "0.59999" <<<"$scene" && fail "scene text has a 17-digit decimal"
for d in /particles/grains/final/position /particles/grains/final/velocity \
    /particles/grains/final/omega /particles/grains/radius /particles/grains/mass; do
    h5dump -a "$d/unit" "$w/same/run.h5" >/dev/null 2>&1 || fail "$d has no unit attribute"
done

# 4. A folder of scene runs analysed: two gamma_n, one seed each.
"$study" run scenes/small.yaml --set material.gamma_n=500 --out "$w/pair/a" --quiet >/dev/null ||
    fail "run a"
"$study" run scenes/small.yaml --set material.gamma_n=2000 --out "$w/pair/b" --quiet >/dev/null ||
    fail "run b"
out=$("$study" analyze "$w/pair" --no-figures 2>&1) || fail "analyze pair: $out"
grep -q "analysing 2 runs of $w/pair" <<<"$out" || fail "not 2 runs: $out"
grep -Eq "wall flow at gamma_n 2000 +W = " <<<"$out" || fail "no wall flow at 2000: $out"
grep -Eq "wall flow at gamma_n 500 +W = " <<<"$out" || fail "no wall flow at 500: $out"
grep -q "warning: fewer than three seeds at gamma_n 2000 (1), 500 (1)" <<<"$out" ||
    fail "no few-seeds warning: $out"
[[ -f $w/pair/analysis/wall_flow.csv ]] || fail "no wall_flow.csv"
grep -q '"key": "wall_flow"' "$w/pair/analysis/transitions.json" || fail "no wall_flow entry"
grep -q '"warnings": \[' "$w/pair/analysis/transitions.json" || fail "no warnings in json"
grep -q "## Warnings" "$w/pair/analysis/report.md" || fail "no Warnings section in report.md"
grep -q "## Wall flow" "$w/pair/analysis/report.md" || fail "no Wall flow section in report.md"
# 5. Figures: every grid value labelled on the log axis, the arrow-scale key and the masked cells
# of Fig. 1, and cm/s on request (gnuplot need not be installed: the scripts and data are checked).
grep -q "set xtics ('2000' 2000, '500' 500)" "$w/pair/analysis/fig2_map.gp" ||
    fail "fig2 tics: $(grep xtics "$w/pair/analysis/fig2_map.gp")"
grep -q "_key.dat' using 1:2:(\$3\*S_1):4 with vectors" "$w/pair/analysis/fig1_fields.gp" ||
    fail "no arrow-scale key in fig1"
[[ -s $w/pair/analysis/fig1_panel1_masked.dat ]] || fail "no masked-cells file"
"$study" analyze "$w/pair" --no-figures --quiet --units cm/s --out "$w/pair/cms" 2>/dev/null ||
    fail "analyze --units cm/s"
head -1 "$w/pair/cms/fig1_panel1.dat" | grep -q "(cm, cm/s)" || fail "fig1 data not in cm/s"
grep -q "set ylabel 'W (cm/s)'" "$w/pair/cms/fig_indicators.gp" || fail "fig_indicators not in cm/s"
out=$("$study" analyze "$w/pair" --no-figures --quiet --units furlongs 2>&1)
[[ $? == 2 ]] && grep -q "units: expected interval or cm/s, got 'furlongs'" <<<"$out" ||
    fail "bad --units accepted: $out"
rm -rf "$w"
echo "ok"
