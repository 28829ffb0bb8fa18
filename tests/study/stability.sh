# The stability study end to end (docs/validation.md, "Numerical stability"): a reduced sweep through
# `study run` and `study analyze`: the dt: auto run completes with a closed ledger, the two
# unstable runs are stopped by the guard with no non-finite value or runaway energy in their
# files, and the analysis exits 0; a study whose dt: auto run is stopped is a violation (exit 1).
source "$(dirname "$0")/lib.sh" "$@"
R=$OUT/mini
expect_rc 1 "$OUT/run.log" "$STUDY" run "$SWEEPS/stability-mini.yaml" --out "$R" --jobs 2
expect_in "$OUT/run.log" "stability-mini: 1 of 3 runs done, 2 failed"
expect_rc 0 "$OUT/analyze.log" "$STUDY" analyze "$R"
A=$R/analysis
expect_in "$A/report.md" "3 runs: **2 stopped by the guard**, **1 completed with a closed ledger**, 0 failed otherwise; **0 violation(s)**"
expect_in "$A/report.md" "1 of 1 \`dt: auto\` runs completed with a closed ledger"
grep -q ',verlet,1,.*,completed,,,,4,.*,0.05,1,0,0,' "$A/stability.csv" ||
    fail "the dt: auto run is not completed with a closed ledger in stability.csv"
grep -q ',verlet,0,0.000275,.*,stopped by guard,shake,.*"energy guard stopped the run after cycle 1' "$A/stability.csv" ||
    fail "Verlet at 4x its stable step not stopped by the energy guard"
grep -q ',gear6,0,1e-05,.*,stopped by guard,shake,.*"stability guard stopped the run.*damping-stability interval' "$A/stability.csv" ||
    fail "Gear-6 at gamma_n = 1e6 not stopped by the guard with a damping diagnosis"

V=$OUT/violation
expect_rc 1 "$OUT/vrun.log" "$STUDY" run "$SWEEPS/stability-violation.yaml" --out "$V"
expect_rc 1 "$OUT/vanalyze.log" "$STUDY" analyze "$V"
expect_in "$OUT/vanalyze.log" "1 stability violation(s)"
expect_in "$V/analysis/report.md" "## VIOLATIONS"
expect_in "$V/analysis/report.md" "dt: auto run did not complete (stopped by guard)"
echo "stability: ok"
