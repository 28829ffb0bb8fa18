# A calibration under MPI (docs/calibration.md, "The calibrate study kind"): a two-wave calibration
# on the small scene (box width, surface height at gamma_n 1000; 12 + 6 runs of 1 + 2 cycles) run
# by `mpirun -n 3` once per wave, as a job script would, until summary.csv says it finished,
# reaches the waves of a local run: the same waves files and the same runs (ids, seeds).
source "$(dirname "$0")/lib.sh" "$@"
MPIRUN="mpirun --allow-run-as-root --oversubscribe -n 3"
cat >"$OUT/c.yaml" <<END_OF_SWEEP
name: tiny-calibrate-mpi
scene: $SRC/studies/scenes/small.yaml
seed: 7
set:
  schedule.transient_cycles: 1
  schedule.averaged_cycles: 2
  output.block_cycles: 1
calibrate:
  factors:
    container.width: {uniform: [24, 40]}
  targets:
    - {response: surface, gamma_n: 1000, value: 30, sd: 1}
  replicas: 2
  waves: {first: 6, per_wave: 3, candidates: 500, max: 2}
END_OF_SWEEP
ended() { grep -q '^# state: finished' "$1/waves/summary.csv" 2>/dev/null; }
expect_rc 0 "$OUT/local.log" "$STUDY" run "$OUT/c.yaml" --out "$OUT/local" --jobs 2 --quiet
ended "$OUT/local" || fail "the local calibration did not finish"
waves=$(grep -c '^[0-9]' "$OUT/local/waves/summary.csv")
[ "$waves" = 2 ] || fail "the local calibration made $waves waves, expected 2 (this test's premise)"
passes=0
until ended "$OUT/mpi"; do
    passes=$((passes + 1))
    [ "$passes" -le 3 ] || fail "the MPI calibration did not finish in $passes passes"
    expect_rc 0 "$OUT/mpi$passes.log" $MPIRUN --enable-recovery "$STUDY" run "$OUT/c.yaml" \
        --out "$OUT/mpi"
done
echo "mpirun: $passes passes"
[ "$passes" = 2 ] || fail "expected one mpirun per wave (2), took $passes"
expect_in "$OUT/mpi1.log" "with 2 MPI workers"
# The same waves; only summary.csv's run_seconds (4th column, the runs' own times) differs.
diff -r -x summary.csv "$OUT/local/waves" "$OUT/mpi/waves" || fail "MPI reached other waves"
diff <(cut -d, --complement -f4 "$OUT/local/waves/summary.csv") \
    <(cut -d, --complement -f4 "$OUT/mpi/waves/summary.csv") || fail "MPI's summary differs"
cmp <(tail -n +2 "$OUT/local/index.csv" | cut -d, -f1-5 | sort) \
    <(tail -n +2 "$OUT/mpi/index.csv" | cut -d, -f1-5 | sort) || fail "MPI ran other runs"
echo "mpi_calibrate: ok"
