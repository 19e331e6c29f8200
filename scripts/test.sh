#!/usr/bin/env bash
# The whole test suite: install what is missing, build, run every test with CTest (but those
# labelled slow: `ctest --test-dir build -L slow`).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
scripts/build.sh
ctest --test-dir build -j"$(nproc)" --output-on-failure --timeout 900 -LE slow
