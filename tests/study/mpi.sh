# MPI executor: mpirun -n 3 (rank 0 dispatches, ranks 1-2 run) gives the same runs, seeds and
# bit-identical datasets as the local executor, and notes that without --enable-recovery a dying
# rank ends the job; a rerun under mpirun --enable-recovery computes nothing; a plain scene under
# mpirun is refused. (A worker rank killed mid-run: mpi_kill.sh.)
source "$(dirname "$0")/lib.sh" "$@"
MPIRUN="mpirun --allow-run-as-root --oversubscribe -n 3"
expect_rc 0 "$OUT/local.log" "$STUDY" run "$SWEEPS/tiny.yaml" --out "$OUT/local" --jobs 2
start=$(date +%s%3N)
expect_rc 0 "$OUT/mpi.log" $MPIRUN "$STUDY" run "$SWEEPS/tiny.yaml" --out "$OUT/mpi"
echo "mpirun wall time: $(($(date +%s%3N) - start)) ms"
expect_in "$OUT/mpi.log" "tiny: 6 of 6 runs done, 0 failed (6 computed now, 0 already done)"
expect_in "$OUT/mpi.log" "with 2 MPI workers"
expect_in "$OUT/mpi.log" "study run: note: mpirun was started without --enable-recovery"
"$CHECK" compare "$OUT/local" "$OUT/mpi" || fail "local and MPI results differ"
"$CHECK" provenance "$OUT/mpi" || fail "provenance"
f=$(ls "$OUT"/mpi/runs/*/run.h5 | head -1)
[ "$("$CHECK" attr "$f" executor)" = mpi ] || fail "executor provenance"
case $("$CHECK" attr "$f" rank) in 1 | 2) ;; *) fail "rank provenance" ;; esac
expect_rc 0 "$OUT/mpi2.log" $MPIRUN --enable-recovery "$STUDY" run "$SWEEPS/tiny.yaml" --out "$OUT/mpi"
expect_in "$OUT/mpi2.log" "(0 computed now, 6 already done)"
! grep -q "without --enable-recovery" "$OUT/mpi2.log" || fail "recovery not detected"
$MPIRUN "$STUDY" run studies/scenes/small.yaml --out "$OUT/plain" >"$OUT/plain.log" 2>&1 &&
    fail "a plain scene under mpirun was run"
cat "$OUT/plain.log"
expect_in "$OUT/plain.log" "is a single scene: under mpirun every rank would write the same run file"
[ ! -e "$OUT/plain" ] || fail "a refused scene wrote output"
echo "ok"
