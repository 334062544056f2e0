#!/usr/bin/env bash
# Quick start, first command: install what glint needs, build it, and check the
# bundled Lambert reference solution against every Lambert case. Prints the
# verdict and writes a report (PNGs, report.json, summary.txt) to out/quickstart/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release -DBUILD_TESTING=OFF >/dev/null
cmake --build --preset release --target glint
meshes=()
[ -d ../shared/meshes ] && meshes=(--meshes ../shared/meshes)
exec ./build/release/harness/glint check --task lambert shaders/lambert.vert shaders/lambert.frag \
  "${meshes[@]}" --report out/quickstart
