# The wall-flow check (issue 13, part 5; ctest transitions.ci_wall_flow): the paper's two
# transitions appear, by the flow's topology, in a 1000-grain bed at 200 cycles (docs/results.md)
# but are not decided on a system small enough for CI, so CI asserts the regime boundary the
# model does show on a small system: the CI system in a 44 cm box (studies/sweeps/
# ci-wall-flow.yaml, 48 runs), where grains move down the walls at gamma_n = 1e4 and up them at
# 500. `study analyze` must locate the wall-flow reversal inside the band of
# tests/study/ci_wall_flow.yaml (derived from sweeps/ci-wall-flow-reference.yaml, 6 seeds x 300
# cycles), with the other transitions' statuses, the regimes, the trend and the values at every
# point; then the same analysis against a band moved off the estimate, which must be rejected.
# Usage: ci_wall_flow.sh STUDY CHECK_TRANSITIONS SRC OUT.
source "$(dirname "$0")/lib.sh" "$@"
BANDS=$SRC/tests/study/ci_wall_flow.yaml
R=$OUT/r
expect_rc 0 "$OUT/run.log" "$STUDY" run sweeps/ci-wall-flow.yaml --out "$R" --quiet
expect_in "$OUT/run.log" "48 of 48 runs done, 0 failed"
expect_rc 0 "$OUT/analyze.log" "$STUDY" analyze "$R" --no-figures --quiet
"$CHECK" "$R/analysis" "$BANDS" || fail "the wall-flow check is outside its bands"
grep -q '"key": "wall_flow"' "$R/analysis/transitions.json" || fail "no wall_flow transition"

# The band is checked: the same analysis against the wall-flow band moved up by its own width
# ([hi, hi^2 / lo], which excludes every estimate inside [lo, hi]) must be rejected.
band=$(sed -nE 's/^  wall_flow: \{status: located, band: \[([0-9.e+]+), ([0-9.e+]+)\]\}.*/\1 \2/p' "$BANDS")
[ -n "$band" ] || fail "no wall_flow band in $BANDS"
read -r lo hi <<<"$band"
awk -v lo="$lo" -v hi="$hi" 'BEGIN { printf "transitions:\n  wall_flow: {status: located, band: [%.6g, %.6g]}\n", hi * 1.000001, hi * hi / lo }' >"$OUT/moved.yaml"
"$CHECK" "$R/analysis" "$OUT/moved.yaml" >"$OUT/moved.log" 2>&1
rc=$?
cat "$OUT/moved.log"
[ "$rc" = 1 ] || fail "the wall flow was accepted in a band that excludes it (check_transitions exit $rc)"
echo "PASS"
