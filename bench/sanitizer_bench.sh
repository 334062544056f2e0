#!/usr/bin/env bash
# The shader sanitizer's cost: `glint check` with --sanitizer off and on, side by
# side in one run (alternating, so load drifts hit both), median of N (default 5)
# wall times each, and their ratio. Shaders: the phong solution (clean: one extra
# render per case) and tests/corpus/gouraud/buggy/pow-clamped-after (flags set:
# three extra renders per case).
#   bash bench/sanitizer_bench.sh [N]
set -euo pipefail
cd "$(dirname "$0")/.."
n=${1:-5}
glint=build/release/harness/glint
median() { sort -n | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
run() {  # TASK VERT FRAG MODE -> wall seconds
  local start end
  start=$(date +%s.%N)
  "$glint" check --task "$1" "$2" "$3" --timeout 120 --sanitizer "$4" >/dev/null 2>&1 || true
  end=$(date +%s.%N)
  echo "$end - $start" | bc -l
}
echo "machine: $(nproc) cores, load $(cut -d' ' -f1-3 /proc/loadavg)"
for pair in "phong shaders/phong.vert shaders/phong.frag" \
            "gouraud tests/corpus/gouraud/buggy/pow-clamped-after/shader.vert tests/corpus/gouraud/buggy/pow-clamped-after/shader.frag"; do
  read -r task vert frag <<<"$pair"
  off=(); on=()
  for _ in $(seq "$n"); do
    off+=("$(run "$task" "$vert" "$frag" off)")
    on+=("$(run "$task" "$vert" "$frag" on)")
  done
  m_off=$(printf '%s\n' "${off[@]}" | median)
  m_on=$(printf '%s\n' "${on[@]}" | median)
  printf '%-60s off %6.2f s  on %6.2f s  ratio %.2f  (median of %d)\n' "$vert" "$m_off" "$m_on" \
    "$(echo "$m_on / $m_off" | bc -l)" "$n"
done
