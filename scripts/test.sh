#!/usr/bin/env bash
# Quick start, second command: install what glint needs, lint (scripts/lint.sh),
# build everything with warnings as errors, and run the whole suite through
# ctest. Then the sanitize preset (clang, ASan + UBSan): the unit and
# reliability tests, a sample of case and corpus tests, and each libFuzzer
# target for 30 s.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release -DBUILD_TESTING=ON -DGLINT_WERROR=ON -DGLINT_DATA_TESTS_ONLY=OFF
# Lint before the build: clang-format on the files .clang-format-files names,
# clang-tidy on the units changed since the merge base with origin/main (on
# main: the last commit), failing only on findings not in .clang-tidy-baseline.
# At most 12 units (a minute or two); scripts/lint.sh --all checks everything.
bash scripts/lint.sh --max-units 12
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
