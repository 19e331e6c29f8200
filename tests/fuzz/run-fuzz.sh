#!/usr/bin/env bash
# Builds the scene-parser fuzz target with clang's libFuzzer (+ ASan/UBSan) and runs it for a
# bounded time over the kept corpus. Usage: tests/fuzz/run-fuzz.sh SECONDS BUILD_DIR
# New inputs that find bugs are kept as regression cases in tests/fuzz/corpus/scene/.
set -euo pipefail
seconds=${1:-30}
out=${2:-build/fuzz}
root=$(cd "$(dirname "$0")/../.." && pwd)
mkdir -p "$out"
if ! command -v clang++ >/dev/null; then echo "clang++ not found (apt-get install clang libclang-rt-14-dev)"; exit 1; fi
gen="$out/generated"
mkdir -p "$gen"
cmake -DINPUT="$root/share/scenes/default.toml" -DOUTPUT="$gen/embedded_default_scene.h" -P "$root/cmake/embed_text.cmake"
sources=("$root"/engine/scene/*.cpp "$root/engine/laws/law_names.cpp" "$root/engine/laws/registry.cpp")
if [ ! -x "$out/fuzz_scene" ] || [ -n "$(find "$root/engine/scene" "$root/tests/fuzz/fuzz_scene.cpp" -newer "$out/fuzz_scene")" ]; then
  # Same toml++ configuration as the program: the parser runs in Debian's shared library.
  clang++ -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
    -DTOML_HEADER_ONLY=0 -DTOML_SHARED_LIB=1 \
    -I"$root" -I"$gen" -I/usr/include/eigen3 "$root/tests/fuzz/fuzz_scene.cpp" "${sources[@]}" \
    -ltomlplusplus -o "$out/fuzz_scene"
fi
work="$out/corpus"
rm -rf "$work" && mkdir -p "$work" && cp "$root"/tests/fuzz/corpus/scene/* "$work"/ 2>/dev/null || true
cp "$root/share/scenes/default.toml" "$work/default.toml"
"$out/fuzz_scene" -max_total_time="$seconds" -max_len=4096 -timeout=10 -print_final_stats=1 \
  -artifact_prefix="$out/" "$work" 2>&1 | tail -20
