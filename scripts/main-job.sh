#!/usr/bin/env bash
# The main job: install what is missing, build, run the default cutting scene and render its
# frames, movie and force plot into out/default/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
scripts/build.sh
build/app/chipdem run --out out/default --render
