# Failure isolation: one run of three trips the stability guard; the others finish, the exit
# status is 1, index.csv and status say why, and the failure is kept (not rerun) until
# --retry-failed. Then a run process that crashes (SIGSEGV sent to it) is recorded as killed by
# that signal while the rest of the shard finishes.
source "$(dirname "$0")/lib.sh" "$@"
R=$OUT/r
expect_rc 1 "$OUT/1.log" "$STUDY" run "$SWEEPS/unstable.yaml" --out "$R" --jobs 2
expect_in "$OUT/1.log" "unstable: 2 of 3 runs done, 1 failed"
expect_in "$OUT/1.log" "FAILED"
row=$(grep ',0.0004,' "$R/index.csv") || fail "no index row for dt = 4e-4"
echo "$row" | grep -q ',failed,' || fail "the unstable run is not failed in index.csv: $row"
echo "$row" | grep -q 'stability guard stopped the run' || fail "index.csv lacks the reason: $row"
[ "$(grep -c ',done,' "$R/index.csv")" = 2 ] || fail "the other two runs are not done"
id=${row%%,*}
[ -f "$R/runs/$id/run.failed.h5" ] || fail "partial data of the failed run not kept"
[ -f "$R/runs/$id/failure.yaml" ] || fail "failure.yaml missing"
[ ! -e "$R/runs/$id/run.h5" ] || fail "a failed run has a run.h5"
"$CHECK" files "$R" || fail "run files"
stamp=$(stat -c %Y.%y "$R/runs/$id/failure.yaml")

expect_rc 1 "$OUT/2.log" "$STUDY" run "$SWEEPS/unstable.yaml" --out "$R"
expect_in "$OUT/2.log" "(0 computed now, 2 already done)"
expect_in "$OUT/2.log" "failed in an earlier invocation; --retry-failed reruns them"
[ "$(stat -c %Y.%y "$R/runs/$id/failure.yaml")" = "$stamp" ] || fail "a failed run was rerun"
expect_rc 0 "$OUT/status.log" "$STUDY" status "$R"
expect_in "$OUT/status.log" "done 2, failed 1, running 0, pending 0"
expect_in "$OUT/status.log" "$id  integrator.dt=0.0004 replica=0: stability guard stopped the run"

expect_rc 1 "$OUT/3.log" "$STUDY" run "$SWEEPS/unstable.yaml" --out "$R" --retry-failed
expect_in "$OUT/3.log" "(1 computed now, 2 already done)"

C=$OUT/crash
"$STUDY" run "$SWEEPS/kill.yaml" --out "$C" --jobs 2 --shard 0/3 >"$OUT/crash.log" 2>&1 &
pid=$!
first_child() { child=$(pgrep -P $pid | head -1) && [ -n "$child" ]; }
wait_until 120 "a run process" first_child
# Mid-run: the process has its run file open (its handlers are the defaults by then).
wait_until 120 "run process $child to open its run file" writing_run_file "$child"
kill -SEGV "$child" || fail "the run process ended too early"
wait $pid
rc=$?
cat "$OUT/crash.log"
[ "$rc" = 1 ] || fail "exit status $rc after a crashed run, expected 1"
expect_in "$OUT/crash.log" "kill: 3 of 4 runs done, 1 failed"
grep -q ',failed,.*killed by signal 11 (Segmentation fault)' "$C/index.csv" ||
    fail "index.csv does not record the crash"
"$CHECK" files "$C" || fail "partial files after a crash"
echo "ok"
