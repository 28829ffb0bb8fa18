# The transition check (issue 6, part 4; issue 17, part 1; ctest label `transitions`): the CI sweep
# studies/sweeps/ci-transitions.yaml (36 runs of the CI system, scenes/ci.yaml) through
# `study run` and `study analyze`, then check_transitions against the bands of
# tests/study/ci_transitions.yaml (derived from sweeps/ci-transitions-reference.yaml; docs/results.md):
# statuses of the four transitions, the located boundary, the regimes, the trend and the values.
# Then the negative controls: the same system on four perturbed engines (studies/sweeps/
# ci-transitions-neg-*.yaml, 1-2 gamma_n each): three the values must reject, the fourth
# (gamma_s x 10) the energy guard; and the checker itself on wrong bands and on transitions in the
# wrong order.
# Usage: ci_transitions.sh STUDY CHECK_TRANSITIONS SRC OUT.
source "$(dirname "$0")/lib.sh" "$@"
BANDS=$SRC/tests/study/ci_transitions.yaml
R=$OUT/r
expect_rc 0 "$OUT/run.log" "$STUDY" run sweeps/ci-transitions.yaml --out "$R" --quiet
expect_in "$OUT/run.log" "36 of 36 runs done, 0 failed"
expect_rc 0 "$OUT/analyze.log" "$STUDY" analyze "$R" --no-figures --quiet
"$CHECK" "$R/analysis" "$BANDS" || fail "transitions outside their bands"

# Negative controls: each perturbed engine must be rejected by the values (exit 1).
for neg in gamma-n:0.5 mu-wall:1 cundall-strack:1; do
    name=${neg%%:*}
    N=$OUT/neg-$name
    expect_rc 0 "$OUT/neg-$name-run.log" "$STUDY" run "sweeps/ci-transitions-neg-$name.yaml" \
        --out "$N" --quiet
    expect_in "$OUT/neg-$name-run.log" "6 of 6 runs done, 0 failed"
    expect_rc 0 "$OUT/neg-$name-analyze.log" "$STUDY" analyze "$N" --no-figures --quiet
    "$CHECK" "$N/analysis" "$BANDS" --values-only --scale-gamma-n "${neg#*:}" >"$OUT/neg-$name.log" 2>&1
    rc=$?
    grep -v '^ok' "$OUT/neg-$name.log"
    [ "$rc" = 1 ] || fail "the perturbed engine '$name' was not rejected (check_transitions exit $rc)"
    echo "negative control $name: rejected"
done
# gamma_s x 10 at the CI system's dt is beyond Verlet's damping limit: the energy guard stops
# every run, so the CI study itself fails.
N=$OUT/neg-gamma-s
expect_rc 1 "$OUT/neg-gamma-s-run.log" "$STUDY" run sweeps/ci-transitions-neg-gamma-s.yaml --out "$N" --quiet
expect_in "$OUT/neg-gamma-s-run.log" "0 of 3 runs done, 3 failed"
[ "$(grep -c ',failed,.*energy guard stopped the run' "$N/index.csv")" = 3 ] ||
    fail "gamma_s x 10: the runs were not stopped by the energy guard"
echo "negative control gamma-s: rejected (energy guard)"

# The checker can fail: a band that excludes every gamma_n of the sweep, a regime turned round.
cat >"$OUT/wrong.yaml" <<'WRONG'
transitions:
  gamma_2_columns: {status: located, band: [1.0e5, 1.0e6]}
regimes:
  - {gamma_n: 10000, bulk: absent}
WRONG
"$CHECK" "$R/analysis" "$OUT/wrong.yaml" >"$OUT/wrong.log" 2>&1
rc=$?
cat "$OUT/wrong.log"
[ "$rc" = 1 ] || fail "check_transitions accepted wrong bands (exit $rc)"
# gamma_1 > gamma_2 is checked when both are located: a synthetic analysis with both, in the
# paper's order (accepted) and turned round (rejected).
for order in 2000:500:0 500:2000:1; do
    F=$OUT/order-${order//:/-}
    mkdir -p "$F"
    g1=${order%%:*}
    rest=${order#*:}
    g2=${rest%%:*}
    cat >"$F/transitions.json" <<JSON
{"transitions": [
 {"key": "gamma_1_pattern", "status": "located", "estimate": $g1},
 {"key": "gamma_2_pattern", "status": "located", "estimate": $g2}]}
JSON
    echo "# gamma_n S_mean S_err D_mean D_err n" >"$F/indicators_mean.dat"
    printf 'transitions:\n  gamma_1_pattern: {status: located, band: [100, 1.0e4]}\n  gamma_2_pattern: {status: located, band: [100, 1.0e4]}\n' >"$F/bands.yaml"
    "$CHECK" "$F" "$F/bands.yaml" >"$F/log" 2>&1
    rc=$?
    cat "$F/log"
    [ "$rc" = "${rest#*:}" ] || fail "gamma_1 = $g1, gamma_2 = $g2: check_transitions exit $rc"
    grep -q "pattern: surface rolls appear at gamma_1" "$F/log" || fail "the order was not checked"
done
echo "PASS"
