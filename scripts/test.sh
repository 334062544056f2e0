#!/usr/bin/env bash
# Quick start, second command: install what glint needs, build everything with
# warnings as errors, and run the whole suite through ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake --preset release -DBUILD_TESTING=ON -DGLINT_WERROR=ON -DGLINT_DATA_TESTS_ONLY=OFF
cmake --build --preset release
ctest --preset release
