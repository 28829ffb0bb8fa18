# A worker rank SIGKILLed mid-run under `mpirun --enable-recovery`: the job ends by itself soon
# after (rank 0 takes the rank as dead after --mpi-timeout 4 s without a heartbeat), index.csv and
# the summary record the lost run, every other run is done, rank 0's verdict is "exit status 1" and
# `study status --check` says so; a rerun computes only the lost run, touches no finished one, and
# the set is bit-identical to a local run.
source "$(dirname "$0")/lib.sh" "$@"
MPIRUN="mpirun --allow-run-as-root --oversubscribe -n 3 --enable-recovery"
R=$OUT/r
now_ms() { date +%s%3N; }

# rank_pid N: the process of MPI rank N of the job writing to $R (its forked runs share its
# environment, but their parent is the rank).
rank_pid() {
    local p parent
    for p in $(pgrep -f -- "--out $R "); do
        grep -qxz "OMPI_COMM_WORLD_RANK=$1" "/proc/$p/environ" 2>/dev/null || continue
        parent=$(ps -o ppid= -p "$p" | tr -d ' ')
        grep -qz '^OMPI_COMM_WORLD_RANK=' "/proc/$parent/environ" 2>/dev/null && continue
        echo "$p"
        return
    done
}

# kill_job: SIGKILLs every process of the job (on a failure, so that nothing is left running).
kill_job() {
    kill -KILL $job $(pgrep -f -- "--out $R ") 2>/dev/null
}

start=$(now_ms)
$MPIRUN "$STUDY" run "$SWEEPS/tiny.yaml" --out "$R" --mpi-timeout 4 >"$OUT/1.log" 2>&1 &
job=$!

# Freeze the run rank 2 is computing (so that it cannot finish), then SIGKILL rank 2 itself; the
# frozen run dies with it (PR_SET_PDEATHSIG).
victim= run=
deadline=$(($(now_ms) + 30000))
while [ -z "$run" ]; do
    [ "$(now_ms)" -lt "$deadline" ] || { kill_job; cat "$OUT/1.log"; fail "rank 2 ran no run within 30 s"; }
    kill -0 $job 2>/dev/null || { cat "$OUT/1.log"; fail "the job ended before rank 2 ran a run"; }
    w=$(rank_pid 2)
    child=
    [ -n "$w" ] && child=$(pgrep -P "$w" | head -1)
    if [ -n "$child" ] && kill -STOP "$child" 2>/dev/null; then
        # The run's id, from its log file (its stdout) once it has opened it.
        id=$(ls -l "/proc/$child/fd" 2>/dev/null | sed -n 's|.*/runs/\([0-9a-f]*\)/run\.log$|\1|p' | head -1)
        if [ -n "$id" ] && [ ! -e "$R/runs/$id/run.h5" ]; then
            victim=$w
            run=$id
            break
        fi
        kill -CONT "$child" 2>/dev/null
    fi
    sleep 0.02
done
kill -KILL "$victim"
killed=$(now_ms)
echo "killed rank 2 (pid $victim) $((killed - start)) ms after the start, while it ran $run"

deadline=$((killed + 30000))
while kill -0 $job 2>/dev/null; do
    [ "$(now_ms)" -lt "$deadline" ] || { kill_job; cat "$OUT/1.log"; fail "the job did not end within 30 s of the kill"; }
    sleep 0.05
done
wait $job
rc=$?
echo "the job ended $(($(now_ms) - killed)) ms after the kill; mpirun exit status $rc"
cat "$OUT/1.log"
# mpirun --enable-recovery exits 0 whatever the ranks return (OpenMPI 4.1); rank 0 says 1.
[ "$rc" = 0 ] || [ "$rc" = 1 ] || fail "mpirun exit status $rc"
no_runner_left "$R"
expect_in "$OUT/1.log" "tiny: 5 of 6 runs done, 0 failed, 1 lost (5 computed now, 0 already done)"
expect_in "$OUT/1.log" "$run  "
expect_in "$OUT/1.log" ": worker rank 2 died (no heartbeat for 4 s)"
expect_in "$OUT/1.log" "study run: exit status 1"
grep -q "^$run,.*,pending,,worker rank 2 died (no heartbeat for 4 s)\$" "$R/index.csv" ||
    fail "index.csv does not record the lost run"
[ "$(grep -c ',done,' "$R/index.csv")" = 5 ] || fail "index.csv: 5 done rows"
"$CHECK" files "$R" --allow-tmp || fail "run files after the kill"
expect_rc 1 "$OUT/status.log" "$STUDY" status --check "$R"
expect_in "$OUT/status.log" "done 5, failed 0, running 0, pending 1"
expect_in "$OUT/status.log" "worker rank 2 died (no heartbeat for 4 s)"
mtimes "$R" >"$OUT/before"

start=$(now_ms)
expect_rc 0 "$OUT/2.log" $MPIRUN "$STUDY" run "$SWEEPS/tiny.yaml" --out "$R" --mpi-timeout 4
echo "rerun: $(($(now_ms) - start)) ms"
expect_in "$OUT/2.log" "tiny: 6 of 6 runs done, 0 failed (1 computed now, 5 already done)"
grep -q "done    $run" "$OUT/2.log" || fail "the lost run was not run"
mtimes "$R" | grep -F -f <(cut -d' ' -f1 "$OUT/before") >"$OUT/after"
cmp "$OUT/before" "$OUT/after" || fail "finished runs were touched"
expect_rc 0 "$OUT/status2.log" "$STUDY" status --check "$R"
expect_rc 0 "$OUT/local.log" "$STUDY" run "$SWEEPS/tiny.yaml" --out "$OUT/local" --jobs 2
"$CHECK" compare "$OUT/local" "$R" || fail "local and MPI results differ"
"$CHECK" files "$R" || fail "run files after the rerun"
echo "ok"
