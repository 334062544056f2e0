#!/usr/bin/env bash
# Regenerates the study in docs/study.md: the Gouraud shader against the
# per-fragment Phong and Blinn-Phong models, and the per-fragment Phong shader
# against its own, on the sphere and the torus, as the tessellation and then the
# image size grow. Each sweep writes into docs/figures/ its CSV, its gnuplot
# script, the PNG gnuplot draws from them, and the table glint prints (with the
# fitted slopes) as .txt.
#
#   bash scripts/study.sh [GLINT]    # GLINT: a built glint (default build/release/harness/glint, built if missing)
#
# The errors are deterministic. The timings are llvmpipe's on the machine it
# runs on (medians of --repeat runs): run it on an otherwise idle machine.
set -euo pipefail
cd "$(dirname "$0")/.."
glint=${1:-${GLINT:-build/release/harness/glint}}
if [ ! -x "$glint" ]; then
  cmake --preset release -DBUILD_TESTING=OFF >/dev/null
  cmake --build --preset release --target glint
fi
out=docs/figures
mkdir -p "$out"
series=(--series gouraud@phong --series gouraud@blinn-phong --series phong)
stamp() { echo "# $(date -u +%Y-%m-%dT%H:%MZ), load average $(cut -d' ' -f1-3 /proc/loadavg) on $(nproc) cores"; }

# 1. Tessellation: segments 8..512 (rings, sides = segments/2) at the cases' 128x128.
#    Slopes fitted from 32 segments on, where every curve has left its coarse plateau.
{ stamp; "$glint" sweep "${series[@]}" --case gouraud/sphere-coarse --case gouraud/torus-directional \
  --vary tessellation=8:512:x2 --fit 32:512 --metric max --repeat 9 \
  --title "Gouraud vs per-fragment models as the mesh is refined (128x128 px, llvmpipe)" \
  -o "$out/study-tessellation.csv"; } | tee "$out/study-tessellation.txt"

# 2. Image size: 64..1024 px square at the cases' own tessellation (sphere 64x32, torus 40x20).
{ stamp; "$glint" sweep "${series[@]}" --case gouraud/sphere-fine --case gouraud/torus-directional \
  --vary size=64:1024:x2 --metric max --repeat 9 \
  --title "Gouraud vs per-fragment models as the image grows (sphere 64x32, torus 40x20, llvmpipe)" \
  -o "$out/study-size.csv"; } | tee "$out/study-size.txt"

# 3. The local slope of the Gouraud error between 128 and 256 segments, just above the 8-bit floor
#    (the same two points as in 1; the errors are deterministic). No plot.
{ stamp; "$glint" sweep --series gouraud@phong --case gouraud/sphere-coarse --case gouraud/torus-directional \
  --vary tessellation=128,256 --repeat 9 --no-plot -o "$out/study-tessellation-local.csv"; } \
  | tee "$out/study-tessellation-local.txt"
