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

# --- engine folders (owner: the engine) ---------------------------------------------------------
# Inside engine/ the folders import only downward, in this order (a folder may include itself and
# any folder on an earlier line; those on one line do not include each other):
#   core
#   text, contact
#   scene, neighbor
#   walls, state
#   integrate, observe
#   io
#   run
engine_rank() {
    case $1 in
    core) echo 0 ;; text | contact) echo 1 ;; scene | neighbor) echo 2 ;; walls | state) echo 3 ;;
    integrate | observe) echo 4 ;; io) echo 5 ;; run) echo 6 ;; *) echo -1 ;;
    esac
}
for dir in engine/*/; do
    from=$(basename "$dir")
    rf=$(engine_rank "$from")
    if [ "$rf" -lt 0 ]; then
        echo "engine/$from/ has no place in the engine's layer order (tests/check_layers.sh)"
        status=1
        continue
    fi
    for tdir in engine/*/; do
        to=$(basename "$tdir")
        [ "$to" = "$from" ] && continue
        rt=$(engine_rank "$to")
        if [ "$rt" -lt 0 ] || [ "$rt" -ge "$rf" ]; then forbid "engine/$from" "engine/$to"; fi
    done
done
# The scene's header stays free of the contact registry (one contact-part edit must not rebuild
# every unit that reads a scene).
hits=$(grep -nE '^[[:space:]]*#[[:space:]]*include[[:space:]]*"engine/contact/registry\.hpp"' \
    engine/scene/scene.hpp)
if [ -n "$hits" ]; then
    echo "engine/scene/scene.hpp must not include engine/contact/registry.hpp: $hits"
    status=1
fi
# --- end of the engine folders -------------------------------------------------------------------
[ "$status" -eq 0 ] && echo "no upward include: theory < engine < analysis < study; engine and study folders in order"
exit "$status"
