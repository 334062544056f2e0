#!/usr/bin/env bash
# The browser cross-check of the five reference solutions on every case:
# per case the largest difference on fully covered pixels, the pixels that
# differ by more than twice the tolerance away from edges and on edges.
#   bash scripts/cross-check-table.sh [GLINT] [MESHES] > table.txt
set -uo pipefail
cd "$(dirname "$0")/.."
glint="${1:-build/release/harness/glint}"
meshes="${2:-../shared/meshes}"
mesh_args=()
[ -d "$meshes" ] && mesh_args=(--meshes "$meshes")
for task in lambert gouraud phong blinn-phong flat; do
  "$glint" check --task "$task" "shaders/$task.vert" "shaders/$task.frag" --root . "${mesh_args[@]}" \
      --timeout 120 --cross-check browser | sed -n '/^cross-check against/,/^cross-check:/p'
done
