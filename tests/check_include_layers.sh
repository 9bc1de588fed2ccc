#!/usr/bin/env bash
# Fails when an #include points the wrong way between sensegraph's parts (DESIGN.md, layout):
#   keyframes/io  -> nothing of sensegraph      keyframes -> keyframes/io
#   core/graph    -> keyframes/io               core/robot -> keyframes
#   core/sim      -> core/robot, keyframes      core/experiment -> core/sim, core/graph, core/robot, keyframes
#   render        -> core, keyframes            app -> everything
# and core/ and keyframes/ never include GL, GLFW, ImGui or (keyframes/) ODE.
# Usage: tests/check_include_layers.sh [SOURCE_DIR]; prints every violation as file:line.
set -u
cd "${1:-$(dirname "$0")/..}" || exit 2

# allowed include prefixes, per folder (the folder itself is always allowed)
declare -A allowed=(
  [keyframes/io]=""
  [keyframes]="keyframes/io/"
  [core/graph]="keyframes/io/"
  [core/robot]="keyframes/"
  [core/sim]="core/robot/ keyframes/"
  [core/experiment]="core/sim/ core/graph/ core/robot/ keyframes/"
  [render]="core/ keyframes/"
)
# most specific folder first
order=(keyframes/io keyframes core/graph core/robot core/sim core/experiment render)
forbidden_third_party='(GL/|GLFW/|glad/|imgui|osmesa|GL\.h)'

status=0
while IFS= read -r -d '' file; do
  folder=""
  for f in "${order[@]}"; do
    case "$file" in "$f"/*) folder=$f; break ;; esac
  done
  [ -n "$folder" ] || continue
  while IFS=: read -r line include; do
    target=$(sed -E 's/.*#include[[:space:]]*[<"]([^">]+)[">].*/\1/' <<<"$include")
    case "$include" in
      *'"'*)
        ok=0
        case "$target" in "$folder"/*) ok=1 ;; esac
        for prefix in ${allowed[$folder]}; do
          case "$target" in "$prefix"*) ok=1 ;; esac
        done
        if [ $ok -eq 0 ]; then
          echo "$file:$line: includes \"$target\": $folder may include only itself${allowed[$folder]:+ and ${allowed[$folder]}}"
          status=1
        fi
        ;;
      *)
        case "$folder" in
          core/* | keyframes*)
            if grep -qE "$forbidden_third_party" <<<"$target"; then
              echo "$file:$line: includes <$target>: no GL, GLFW or ImGui under $folder"
              status=1
            fi
            if [ "${folder%%/*}" = keyframes ] && grep -qE '^ode/' <<<"$target"; then
              echo "$file:$line: includes <$target>: keyframes/ never includes ODE"
              status=1
            fi
            ;;
        esac
        ;;
    esac
  done < <(grep -nE '^[[:space:]]*#[[:space:]]*include' "$file")
done < <(find keyframes core render \( -name '*.h' -o -name '*.cpp' \) -print0 | sort -z)
[ $status -eq 0 ] && echo "include layers: ok"
exit $status
