#!/usr/bin/env bash
# Runs every buggy corpus shader with a diagnosis.txt (and every valid one) and
# prints how many get the expected diagnosis, and whether any valid shader is
# diagnosed. Usage: scripts/diagnosis-score.sh [GLINT] [MESHES]
set -uo pipefail
cd "$(dirname "$0")/.."
glint=${1:-build/release/harness/glint}
meshes=${2:-../shared/meshes}
out=$(mktemp -d)
right=0 total=0 valid_diagnosed=0 valid_total=0
for dir in tests/corpus/*/buggy/* tests/corpus/*/valid/*; do
  [ -f "$dir/shader.vert" ] || continue
  task=$(echo "$dir" | cut -d/ -f3)
  kind=$(echo "$dir" | cut -d/ -f4)
  [ "$kind" = buggy ] && [ ! -f "$dir/diagnosis.txt" ] && continue
  extra=()
  [ -f "$dir/args.txt" ] && mapfile -t extra < "$dir/args.txt"
  json="$out/$(echo "$dir" | tr / _).json"
  "$glint" check --task "$task" "$dir/shader.vert" "$dir/shader.frag" --meshes "$meshes" --timeout 300 \
    "${extra[@]}" --json "$json" > /dev/null 2>&1
  got=$(python3 -c "import json,sys; d=json.load(open(sys.argv[1])).get('diagnosis') or {}; print(d.get('mistake') or ('ambiguous:' + ','.join(d.get('also_possible', [])) if d else ''))" "$json" 2>/dev/null)
  if [ "$kind" = buggy ]; then
    want=$(head -n1 "$dir/diagnosis.txt")
    total=$((total + 1))
    if [ "$got" = "$want" ]; then right=$((right + 1)); else echo "MISS $dir: want $want, got '${got}'"; fi
  else
    valid_total=$((valid_total + 1))
    if [ -n "$got" ]; then valid_diagnosed=$((valid_diagnosed + 1)); echo "VALID DIAGNOSED $dir: $got"; fi
  fi
done
echo "named right: $right of $total buggy shaders; valid shaders diagnosed: $valid_diagnosed of $valid_total"
rm -rf "$out"
