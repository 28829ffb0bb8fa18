#!/usr/bin/env bash
# The layers import only downward (theory < engine < analysis, study): fails on any #include in
# theory/ of engine/, analysis/ or study/, in engine/ of analysis/ or study/, in analysis/ of
# study/, and inside study/ of a folder above (design < sweep < exec < cli). Usage:
# check_layers.sh SOURCE_DIR.
cd "$1" || exit 2
status=0
# forbid FOLDER TARGET...: every '#include "TARGET/..."' in FOLDER is an upward import.
forbid() {
    local folder=$1
    shift
    local target hits
    for target in "$@"; do
        hits=$(grep -rnE "^[[:space:]]*#[[:space:]]*include[[:space:]]*[\"<]$target/" \
            --include='*.cpp' --include='*.hpp' --include='*.in' "$folder")
        if [ -n "$hits" ]; then
            echo "$folder/ must not include $target/:"
            echo "$hits"
            status=1
        fi
    done
}
forbid theory engine analysis study
forbid engine analysis study
forbid analysis study
# Inside study/: design < sweep < exec < cli (study/design/hash.hpp serves both design and sweep).
forbid study/design study/sweep study/exec study/cli
forbid study/sweep study/exec study/cli
forbid study/exec study/cli
[ "$status" -eq 0 ] && echo "no upward include: theory < engine < analysis < study"
exit "$status"
