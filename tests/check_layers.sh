#!/usr/bin/env bash
# The layers import only downward (theory < engine < analysis, study): fails on any #include in
# theory/ of engine/, analysis/ or study/, in engine/ of analysis/ or study/, and in analysis/ of
# study/; inside study/ of a folder above (design < sweep < exec < cli); inside engine/ and
# analysis/, the folder orders below. Usage: check_layers.sh SOURCE_DIR.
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
# Inside analysis/ (ARCHITECTURE.md, "Layers"): every folder has a level and includes only
# folders of a lower level (and itself), so no include runs back up and siblings stay apart; a
# folder missing from the list fails until it is given its level.
analysis_levels=(
    "fields output plot emulate"                    # 0: fields and files; the gnuplot runner; emulators
    "options profiles eta"                          # 1: options; column profiles; the eta table
    "flow"                                          # 2: one run's flow classified
    "run order"                                     # 3: the one analysis of one run; step fits, grid decisions
    "transitions accuracy"                          # 4: transitions; accuracy (and its helpers)
    "report sensitivity stability phase gsa view"   # 5: the analysis kinds and the viewers
    "convergence"                                   # 6: the damping analysis at many settings
    "cli"                                           # 7: the commands
)
declare -A level
for i in "${!analysis_levels[@]}"; do
    for f in ${analysis_levels[$i]}; do level[$f]=$i; done
done
for dir in analysis/*/; do
    folder=$(basename "$dir")
    if [ -z "${level[$folder]+x}" ]; then
        echo "analysis/$folder/ has no level in tests/check_layers.sh (analysis_levels)"
        status=1
        continue
    fi
    while IFS= read -r hit; do
        [ -n "$hit" ] || continue
        target=$(sed -E 's#.*include[[:space:]]*"analysis/([a-z_]+)/.*#\1#' <<<"${hit#*:*:}")
        [ "$target" = "$folder" ] && continue
        if [ -z "${level[$target]+x}" ] || [ "${level[$target]}" -ge "${level[$folder]}" ]; then
            echo "analysis/$folder/ (level ${level[$folder]}) must not include analysis/$target/ (level ${level[$target]:-none}): $hit"
            status=1
        fi
    done < <(grep -rnE '^[[:space:]]*#[[:space:]]*include[[:space:]]*"analysis/[a-z_]+/' \
        --include='*.cpp' --include='*.hpp' "$dir")
done
order=$(printf ' < %s' "${analysis_levels[@]}")
[ "$status" -eq 0 ] && echo "no upward include: theory < engine < analysis < study; analysis:${order:2}"
exit "$status"
