# Ctrl-C: SIGINT stops the runner cleanly (exit 130): the runs in flight are killed and leave no
# file that looks complete, index.csv marks them pending, and nothing is left running.
source "$(dirname "$0")/lib.sh" "$@"
R=$OUT/r
"$STUDY" run "$SWEEPS/kill.yaml" --out "$R" --jobs 2 >"$OUT/1.log" 2>&1 &
pid=$!
wait_until 300 "a complete run" at_least 1 complete_count "$R"
kill -INT $pid
wait $pid
rc=$?
cat "$OUT/1.log"
[ "$rc" = 130 ] || fail "exit status $rc after SIGINT, expected 130"
expect_in "$OUT/1.log" "interrupted by signal 2"
no_runner_left "$R"
"$CHECK" files "$R" || fail "partial files after SIGINT"
! grep -q ',running,' "$R/index.csv" || fail "index.csv still says running"
grep -q ',pending,' "$R/index.csv" || fail "no pending run after the interruption"
[ "$(grep -c ',done,' "$R/index.csv")" = "$(complete_count "$R")" ] || fail "index.csv vs files"
echo "ok"
