# The CI transition check: on a system small enough for CI the model shows two regime
# boundaries, which CI asserts: the CI system in a 44 cm box (studies/sweeps/ci-wall-flow.yaml,
# 48 runs of 300 cycles), where grains move down the walls at gamma_n = 1e4 and up them at 500,
# and the seed-pooled flow's surface cell strengthens and bulk cell weakens as gamma_n falls.
# `study analyze` must locate the wall-flow reversal, gamma_1_flow and gamma_2_flow_half
# inside the bands of tests/study/ci_wall_flow.yaml (derived from
# sweeps/ci-wall-flow-reference.yaml, 6 seeds x 300 cycles, other seeds), the other transitions' statuses (the seed-fraction rows undetermined: their
# grid values are decided as one Holm family, which 6 seeds cannot), the regimes, the trend and
# the values at every point; then the same analysis against each band moved off its estimate,
# which must be rejected.
# Usage: ci_wall_flow.sh STUDY CHECK_TRANSITIONS SRC OUT.
source "$(dirname "$0")/lib.sh" "$@"
BANDS=$SRC/tests/study/ci_wall_flow.yaml
R=$OUT/r
expect_rc 0 "$OUT/run.log" "$STUDY" run sweeps/ci-wall-flow.yaml --out "$R" --quiet
expect_in "$OUT/run.log" "48 of 48 runs done, 0 failed"
expect_rc 0 "$OUT/analyze.log" "$STUDY" analyze "$R" --no-figures --quiet
"$CHECK" "$R/analysis" "$BANDS" || fail "the transition check is outside its bands"

# The bands are checked: the same analysis against each located band moved up by its own width
# ([hi, hi^2 / lo], which excludes every estimate inside [lo, hi]) must be rejected.
for key in wall_flow gamma_1_flow gamma_2_flow_half; do
    grep -q "\"key\": \"$key\"" "$R/analysis/transitions.json" || fail "no $key transition"
    band=$(sed -nE "s/^  $key: \{status: located, band: \[([0-9.e+]+), ([0-9.e+]+)\]\}.*/\1 \2/p" "$BANDS")
    [ -n "$band" ] || fail "no $key band in $BANDS"
    read -r lo hi <<<"$band"
    awk -v k="$key" -v lo="$lo" -v hi="$hi" 'BEGIN { printf "transitions:\n  %s: {status: located, band: [%.6g, %.6g]}\n", k, hi * 1.000001, hi * hi / lo }' >"$OUT/moved-$key.yaml"
    "$CHECK" "$R/analysis" "$OUT/moved-$key.yaml" >"$OUT/moved-$key.log" 2>&1
    rc=$?
    cat "$OUT/moved-$key.log"
    [ "$rc" = 1 ] || fail "$key was accepted in a band that excludes it (check_transitions exit $rc)"
done
echo "PASS"
