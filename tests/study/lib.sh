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

# no_runner_left DIR: no process (the runner or a forked run) still has DIR on its command line.
no_runner_left() {
    sleep 0.5
    if pgrep -f -- "$1" >/dev/null; then
        pgrep -af -- "$1" >&2
        fail "processes of a killed runner are still alive"
    fi
}
