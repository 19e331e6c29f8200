#!/usr/bin/env bash
# Builds the scene-parser (+ --set) and study-parser fuzz targets with clang's libFuzzer
# (+ ASan/UBSan) and runs each for a bounded time over its kept corpus.
# Usage: tests/fuzz/run-fuzz.sh SECONDS BUILD_DIR
# Inputs that find bugs are kept as regression cases in tests/fuzz/corpus/{scene,study}/.
set -euo pipefail
seconds=${1:-30}
out=${2:-build/fuzz}
root=$(cd "$(dirname "$0")/../.." && pwd)
mkdir -p "$out"
if ! command -v clang++ >/dev/null; then echo "clang++ not found (apt-get install clang libclang-rt-14-dev)"; exit 1; fi
gen="$out/generated"
mkdir -p "$gen"
cmake -DINPUT="$root/share/scenes/default.toml" -DOUTPUT="$gen/embedded_default_scene.h" -P "$root/cmake/embed_text.cmake"
cmake -DINPUT_DIR="$root/share/materials" -DOUTPUT="$gen/embedded_material_presets.h" -P "$root/cmake/embed_materials.cmake"
sources=("$root"/engine/scene/*.cpp "$root/engine/laws/law_names.cpp" "$root/engine/laws/registry.cpp")
build() {  # NAME EXTRA_SOURCES...
  local name=$1; shift
  if [ ! -x "$out/$name" ] || [ -n "$(find "$root/engine/scene" "$root/studies" "$root/tests/fuzz" -newer "$out/$name" -name '*.[ch]*')" ]; then
    # Same toml++ configuration as the program: the parser runs in Debian's shared library.
    clang++ -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
      -DTOML_HEADER_ONLY=0 -DTOML_SHARED_LIB=1 \
      -I"$root" -I"$gen" -I/usr/include/eigen3 "$root/tests/fuzz/$name.cpp" "${sources[@]}" "$@" \
      -ltomlplusplus -o "$out/$name"
  fi
}
run() {  # NAME CORPUS SEEDS...
  local name=$1 corpus=$2; shift 2
  local work="$out/corpus-$corpus"
  rm -rf "$work" && mkdir -p "$work"
  cp "$root/tests/fuzz/corpus/$corpus"/* "$work"/ 2>/dev/null || true
  [ $# -gt 0 ] && cp "$@" "$work"/
  "$out/$name" -max_total_time="$seconds" -max_len=4096 -timeout=10 -print_final_stats=1 \
    -artifact_prefix="$out/$name-" "$work" 2>&1 | tail -8
}
build fuzz_scene
build fuzz_study "$root"/studies/study_definition.cpp $(ls "$root"/studies/study_error.cpp 2>/dev/null)
run fuzz_scene scene "$root/share/scenes/default.toml"
run fuzz_study study "$root/share/studies/validation.toml"  # a seed with [[also]]
