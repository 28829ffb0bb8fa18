# Phase maps (docs/analysis.md, "Phase maps"): a 2 x 2 grid (gamma_n x container.width) of the
# tiny scene, 2 replicas, analysed with kind: phase-map: every output is written, phase.csv has one
# row per grid point with its runs and a class, the report holds the grid; a study whose points
# hold two scenes (a third key varied) is refused, naming the point; too few axes are refused.
source "$(dirname "$0")/lib.sh" "$@"
cat >"$OUT/p.yaml" <<EOF2
name: tiny-phase
scene: $SWEEPS/tiny_scene.yaml
seed: 5
replicas: 2
vary:
  material.gamma_n: [200, 5000]
  container.width: [28, 32]
analysis:
  kind: phase-map
  axes: [material.gamma_n, container.width]
EOF2
P=$OUT/p
expect_rc 0 "$OUT/run.log" "$STUDY" run "$OUT/p.yaml" --out "$P" --jobs 2 --quiet
expect_rc 0 "$OUT/an.log" "$STUDY" analyze "$P" --no-figures
for f in phase.csv phase_runs.csv phase_boundaries.csv report.md; do
    [ -s "$P/analysis/$f" ] || fail "missing $f"
done
[ "$(grep -vc '^#' "$P/analysis/phase.csv")" = 5 ] || fail "phase.csv: header + 4 points"
[ "$(grep -vc '^#' "$P/analysis/phase_runs.csv")" = 9 ] || fail "phase_runs.csv: header + 8 runs"
awk -F, '!/^#/ && NR > 3 && ($3 != 2 || $9 !~ /^(up|down|undetermined)$/) {bad = 1} END {exit bad}' \
    "$P/analysis/phase.csv" || fail "every point: 2 runs and a class"
expect_in "$P/analysis/report.md" "| container.width \\ material.gamma_n | 200 | 5000 |"
expect_in "$P/analysis/report.md" "## Boundaries"

# A third key varied: two scenes at one grid point.
sed -e 's/  container.width: \[28, 32\]/  container.width: [28, 32]\n  material.mu: [0.4, 0.5]/' \
    "$OUT/p.yaml" >"$OUT/q.yaml"
expect_rc 0 "$OUT/runq.log" "$STUDY" run "$OUT/q.yaml" --out "$OUT/q" --jobs 2 --quiet
expect_rc 2 "$OUT/anq.log" "$STUDY" analyze "$OUT/q" --no-figures
expect_in "$OUT/anq.log" "differ in keys other than the seed"
# One axis only.
sed -e '/container.width/d' -e '/material.mu/d' -e 's/  axes: .*//' "$OUT/p.yaml" >"$OUT/r.yaml"
expect_rc 0 "$OUT/runr.log" "$STUDY" run "$OUT/r.yaml" --out "$OUT/r" --jobs 2 --quiet
expect_rc 2 "$OUT/anr.log" "$STUDY" analyze "$OUT/r" --no-figures
expect_in "$OUT/anr.log" "a phase map needs two axes"
echo ok
