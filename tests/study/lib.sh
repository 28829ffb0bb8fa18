# Shared set-up of the study runner's shell tests. Usage: source lib.sh STUDY CHECK SRC OUT
# (the study binary, the check_runs helper, the source tree, a scratch folder emptied here).
set -u
STUDY=$1
CHECK=$2
SRC=$3
OUT=$4
SWEEPS=$SRC/tests/data/sweeps
rm -rf "$OUT"
mkdir -p "$OUT"
cd "$SRC" || exit 1

fail() {
    echo "FAIL: $*" >&2
    exit 1
}

# On any exit (a failure before `wait` included) the runners this test started in the background
# and their run processes are killed, by pid: none is left orphaned to hold the scratch folder.
cleanup() {
    local p
    for p in $(jobs -p); do
        pkill -KILL -P "$p" 2>/dev/null
        kill -KILL "$p" 2>/dev/null
    done
}
trap cleanup EXIT

# wait_until SECONDS WHAT CMD...: polls CMD until it succeeds; fails, naming WHAT, after SECONDS.
# The limit is generous (a loaded machine is slow); the wait ends as soon as the state is seen.
wait_until() {
    local limit=$1 what=$2
    shift 2
    local end=$((SECONDS + limit))
    until "$@"; do
        [ "$SECONDS" -lt "$end" ] || fail "timed out after $limit s waiting for $what"
        sleep 0.02
    done
}

# expect_rc WANT LOG CMD...: runs CMD with its output in LOG, fails unless the exit status is WANT.
expect_rc() {
    local want=$1 log=$2
    shift 2
    "$@" >"$log" 2>&1
    local rc=$?
    cat "$log"
    [ "$rc" = "$want" ] || fail "exit status $rc, expected $want: $*"
}

# expect_in LOG TEXT: fails unless LOG contains TEXT (fixed string).
expect_in() {
    grep -qF -- "$2" "$1" || fail "'$2' not in $1"
}

# mtimes DIR: "path mtime" of every run.h5 below DIR, sorted.
mtimes() {
    find "$1" -name run.h5 -printf '%p %T@\n' | sort
}

# complete_count DIR: number of run.h5 files (they appear only by rename, complete).
complete_count() {
    find "$1" -name run.h5 2>/dev/null | wc -l
}

# at_least N CMD...: the number CMD prints is >= N.
at_least() {
    local n=$1
    shift
    [ "$("$@")" -ge "$n" ]
}

# no_process_on DIR: no process has DIR on its command line.
no_process_on() {
    ! pgrep -f -- "$1" >/dev/null
}

# no_runner_left DIR: no process (the runner or a forked run) still has DIR on its command line
# once the kill has been delivered (SIGKILLed runs end asynchronously: wait for them, 30 s at most).
no_runner_left() {
    if ! (wait_until 30 "the killed runner's processes to end" no_process_on "$1"); then
        pgrep -af -- "$1" >&2
        fail "processes of a killed runner are still alive"
    fi
}

# writing_run_file PID: process PID has a run file (run.h5.tmp) open, i.e. its run is under way.
writing_run_file() {
    ls -l "/proc/$1/fd" 2>/dev/null | grep -q 'run\.h5\.tmp'
}
