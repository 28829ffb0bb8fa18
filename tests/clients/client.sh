#!/usr/bin/env bash
# Runs one client test (tests/clients/CMakeLists.txt). NEEDS lists what it needs, each as
# prog:NAME (a program on PATH) or py:MODULE (importable by INTERPRETER). If something is missing
# the test is skipped (exit 77) on a developer's machine, and FAILS when CI=true: CI installs the
# clients (.ci/run), so a missing one there is a broken set-up, not a reason to pass.
# Usage: client.sh INTERPRETER "NEEDS" SCRIPT ARGS...
set -u
interp=$1
needs=$2
shift 2
missing=()
command -v "$interp" >/dev/null 2>&1 || missing+=("$interp")
for n in $needs; do
    case $n in
    prog:*) command -v "${n#prog:}" >/dev/null 2>&1 || missing+=("${n#prog:}") ;;
    py:*)
        if command -v "$interp" >/dev/null 2>&1; then
            "$interp" -c "import ${n#py:}" >/dev/null 2>&1 || missing+=("python module ${n#py:} for $interp")
        fi
        ;;
    esac
done
if [ ${#missing[@]} -gt 0 ]; then
    msg="missing: ${missing[*]} (Debian 12: apt-get install python3-paraview python3-ase python3-h5py lammps)"
    if [ "${CI:-}" = true ]; then
        echo "FAIL (CI=true): $msg" >&2
        exit 1
    fi
    echo "SKIPPED: $msg" >&2
    exit 77
fi
exec "$interp" "$@"
