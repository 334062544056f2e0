#!/usr/bin/env bash
# Quick start, second command: install what glint needs, build everything with
# warnings as errors, and run the whole suite through ctest. Then the
# sanitize preset (clang, ASan + UBSan): the unit and reliability tests, a
# sample of case and corpus tests, and each libFuzzer target for 30 s.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release -DBUILD_TESTING=ON -DGLINT_WERROR=ON -DGLINT_DATA_TESTS_ONLY=OFF
cmake --build --preset release
ctest --preset release

if command -v clang++ >/dev/null 2>&1; then
  cmake --preset sanitize -DGLINT_FUZZ=ON
  cmake --build --preset sanitize
  ctest --preset sanitize -L 'unit|reliability|fuzz|sanitize-sample'
else
  echo "test.sh: clang++ not found: no sanitize build, no fuzzing" >&2
  exit 1
fi
