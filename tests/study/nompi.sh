# A build without MPI refuses to run a sweep under mpirun, with a message that says why and what
# to do, and writes nothing. study_nompi is the study command linked with the no-MPI variant of
# study/exec/mpi.cpp, the one source that GS_HAVE_MPI changes (no second build needed).
source "$(dirname "$0")/lib.sh" "$@"
NOMPI=$(dirname "$CHECK")/study_nompi
[ -x "$NOMPI" ] || fail "$NOMPI not built"
mpirun --allow-run-as-root --oversubscribe -n 2 "$NOMPI" run "$SWEEPS/tiny.yaml" --out "$OUT/r" \
    >"$OUT/1.log" 2>&1
rc=$?
cat "$OUT/1.log"
[ "$rc" = 2 ] || fail "exit status $rc, expected 2"
expect_in "$OUT/1.log" "study run: started by an MPI launcher with 2 ranks, but this build has no MPI support"
expect_in "$OUT/1.log" "run without mpirun (--jobs N), split with --shard K/N, or rebuild with MPI"
[ "$(grep -c 'this build has no MPI support' "$OUT/1.log")" = 1 ] || fail "printed by more than rank 0"
[ ! -e "$OUT/r" ] || fail "a refused run wrote output"
# Without a launcher the same binary runs the sweep locally.
expect_rc 0 "$OUT/2.log" "$NOMPI" run "$SWEEPS/tiny.yaml" --out "$OUT/r" --jobs 2 --quiet
expect_in "$OUT/2.log" "tiny: 6 of 6 runs done"
echo "ok"
