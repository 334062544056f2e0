#!/usr/bin/env bash
# glint's performance side by side with piglit's shader_runner, in one run:
# machine, Mesa and cores; check vs piglit (one file per process, batch);
# marginal cost per case vs per file; CPU reference vs GL render by image size,
# and the reference's stages under Google Benchmark (bench/reference_bench.cpp);
# failing vs passing check; grade throughput before/after; peak RSS of the GL
# child. Medians over repeats, ratios printed. Results: docs/performance.md.
#   bash bench/run.sh [--glint build/release/harness/glint] [--repeats N] [--submissions N]
#                     [--baseline BEFORE_GLINT] [--cross-check | --cross-check-only] [--ctest]
# Each ratio is printed with issue 23's before value; --baseline measures a
# before binary's failing/passing pair in the same rounds.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
exec python3 "$here/glint_bench.py" --root "$(dirname "$here")" "$@"
