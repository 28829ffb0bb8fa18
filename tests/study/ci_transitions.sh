# The transition check (issue 6, part 4; ctest label `transitions`): the CI sweep
# studies/sweeps/ci-transitions.yaml (36 runs of the CI system, scenes/ci.yaml) through
# `study run` and `study analyze`, then check_transitions against the bands of
# tests/study/ci_transitions.yaml (derived from sweeps/ci-transitions-reference.yaml; docs/results.md). Usage: ci_transitions.sh STUDY CHECK_TRANSITIONS SRC OUT.
source "$(dirname "$0")/lib.sh" "$@"
R=$OUT/r
expect_rc 0 "$OUT/run.log" "$STUDY" run sweeps/ci-transitions.yaml --out "$R" --quiet
expect_in "$OUT/run.log" "36 of 36 runs done, 0 failed"
expect_rc 0 "$OUT/analyze.log" "$STUDY" analyze "$R" --no-figures --quiet
"$CHECK" "$R/analysis" "$SRC/tests/study/ci_transitions.yaml" || fail "transitions outside their bands"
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
echo "PASS"
