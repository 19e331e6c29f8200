#!/usr/bin/env bash
# Builds the fuzz targets with clang's libFuzzer (+ ASan/UBSan) and runs each for RUNS inputs
# (seeded, so a run is reproducible) over its kept corpus:
#   fuzz_scene     scene text + --set overrides (loads, prints, reloads)
#   fuzz_study     study files
#   fuzz_set       --set texts alone: parsed, loaded over the default scene, applied to a study
#   fuzz_run_file  the run.h5 reader on damaged copies of a real run.h5 (CHIPDEM runs a tiny cut)
# Usage: tests/fuzz/run-fuzz.sh RUNS BUILD_DIR CHIPDEM [TARGET...]
# Prints, per target, the inputs run and the seconds taken. Inputs that find bugs are kept as
# regression cases in tests/fuzz/corpus/{scene,study,set,run}/.
set -euo pipefail
runs=${1:-100000}
out=${2:-build/fuzz}
chipdem=${3:-build/app/chipdem}
shift 3 || shift $#
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(fuzz_scene fuzz_study fuzz_set fuzz_run_file)
root=$(cd "$(dirname "$0")/../.." && pwd)
mkdir -p "$out"
out=$(cd "$out" && pwd)
if ! command -v clang++ >/dev/null; then echo "clang++ not found (apt-get install clang libclang-rt-14-dev)"; exit 1; fi
gen="$out/generated"
mkdir -p "$gen"
cmake -DINPUT="$root/share/scenes/default.toml" -DOUTPUT="$gen/embedded_default_scene.h" -P "$root/cmake/embed_text.cmake"
cmake -DINPUT="$root/share/studies/smoke.toml" -DNAME=kEmbeddedSmokeStudy -DOUTPUT="$gen/embedded_smoke_study.h" \
  -P "$root/cmake/embed_text.cmake"
cmake -DINPUT_DIR="$root/share/materials" -DOUTPUT="$gen/embedded_material_presets.h" -P "$root/cmake/embed_materials.cmake"
# Every scene key (dotted and bare) and table, for the mutator to splice in.
awk '/^\[[a-z_.]+\]/ { t = substr($1, 2, length($1) - 2); print "\"[" t "]\""; next }
     /^[a-z_0-9]+ *=/ { k = $1; sub(/=.*/, "", k); print "\"" k "\""; if (t != "") print "\"" t "." k "\"" }' \
  "$root/share/scenes/default.toml" | sort -u > "$gen/keys.dict"
scene_sources=("$root"/engine/scene/*.cpp "$root/engine/laws/law_names.cpp" "$root/engine/laws/registry.cpp")
study_sources=("$root/studies/study_definition.cpp" $(ls "$root"/studies/study_error.cpp 2>/dev/null || true))
hdf5=(-L/usr/lib/x86_64-linux-gnu/hdf5/serial -lhdf5)
# Same toml++ configuration as the program: the parser runs in Debian's shared library. -O2 and
# no comparison tracing (the key dictionary does its work): about 4x the inputs per second of
# -O1 with it. The run.h5 target goes without ASan: HDF5 allocates and frees hundreds of KB per
# file opened, which ASan maps and unmaps every time (7x slower); it keeps UBSan, and the
# standard library's bounds checks catch an index past a vector's end.
flags=(-std=c++17 -O2 -g -fno-sanitize-recover=undefined -fno-sanitize-coverage=trace-cmp
       -DTOML_HEADER_ONLY=0 -DTOML_SHARED_LIB=1 -I"$root" -I"$gen" -I/usr/include/eigen3 -I/usr/include/hdf5/serial)
sanitizers() { if [ "$1" = fuzz_run_file ]; then echo fuzzer,undefined; else echo fuzzer,address,undefined; fi; }
# Each source compiled once per sanitizer set into $out/obj-*/, again only when it or a header
# it may include changed (or this script did).
compile() {  # SANITIZERS SOURCE -> prints the object
  local san=$1 src=$2 dir obj extra=()
  [ "$san" = fuzzer,undefined ] && extra=(-D_GLIBCXX_ASSERTIONS)
  dir="$out/obj-${san//,/_}"
  obj="$dir/$(echo "${src#"$root"/}" | tr / _).o"
  mkdir -p "$dir"
  if [ ! -e "$obj" ] || [ "$src" -nt "$obj" ] || [ "$0" -nt "$obj" ] ||
     [ -n "$(find "$root/engine/scene" "$root/engine/io" "$root/studies" -name '*.h' -newer "$obj" | head -1)" ]; then
    clang++ "${flags[@]}" -fsanitize="$san" "${extra[@]}" -c "$src" -o "$obj" >&2 || return 1
  fi
  echo "$obj"
}
build() {  # NAME SOURCES... [-- LINK_FLAGS...]
  local name=$1 san obj objs=() link=(); shift
  san=$(sanitizers "$name")
  while [ $# -gt 0 ] && [ "$1" != -- ]; do obj=$(compile "$san" "$1") || return 1; objs+=("$obj"); shift; done
  [ "${1:-}" = -- ] && { shift; link=("$@"); }
  obj=$(compile "$san" "$root/tests/fuzz/$name.cpp") || return 1
  clang++ -fsanitize="$san" "${objs[@]}" "$obj" -ltomlplusplus "${link[@]}" -o "$out/$name"
}
fuzz() {  # NAME CORPUS SEEDS...
  local name=$1 corpus=$2; shift 2
  local work="$out/corpus-$corpus"
  rm -rf "$work" && mkdir -p "$work"
  cp "$root/tests/fuzz/corpus/$corpus"/* "$work"/ 2>/dev/null || true
  [ $# -gt 0 ] && cp "$@" "$work"/
  local t0 t1 log="$out/$name.log" dict=()
  [ "$name" = fuzz_run_file ] || dict=(-dict="$gen/keys.dict")
  t0=$(date +%s.%N)
  # -max_total_time only bounds a machine far slower than expected.
  # A small quarantine and no allocation stacks: ASan still finds every bad access, for a
  # quarter of the time per input.
  # (and for the run.h5 target: glibc keeps freed blocks instead of unmapping them, 4x faster)
  if ! ASAN_OPTIONS=malloc_context_size=0:quarantine_size_mb=16 \
       MALLOC_MMAP_THRESHOLD_=1073741824 MALLOC_TRIM_THRESHOLD_=1073741824 MALLOC_TOP_PAD_=268435456 \
       "$out/$name" -runs="$runs" -seed=1 -max_total_time=900 -max_len=4096 -timeout=10 -rss_limit_mb=4096 \
       "${dict[@]}" -print_final_stats=1 -artifact_prefix="$out/$name-" "$work" > "$log" 2>&1; then
    tail -40 "$log"
    echo "$name: FAILED (the input is kept as $out/$name-*; add it to tests/fuzz/corpus/$corpus/ once fixed)"
    return 1
  fi
  t1=$(date +%s.%N)
  local done
  done=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  printf '%s: %s inputs in %.1f s (%s exec/s)\n' "$name" "$done" "$(awk "BEGIN { print $t1 - $t0 }")" \
    "$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log")"
  if [ "${done:-0}" -lt "$runs" ]; then echo "$name: only $done of $runs inputs within the time bound"; return 1; fi
}
status=0
for t in "${targets[@]}"; do
  case $t in
    fuzz_scene)
      build fuzz_scene "${scene_sources[@]}"
      fuzz fuzz_scene scene "$root/share/scenes/default.toml" || status=1 ;;
    fuzz_study)
      build fuzz_study "${scene_sources[@]}" "${study_sources[@]}"
      fuzz fuzz_study study "$root/share/studies/validation.toml" || status=1 ;;  # a seed with [[also]]
    fuzz_set)
      build fuzz_set "${scene_sources[@]}" "${study_sources[@]}" "$root/studies/study_command_line.cpp"
      fuzz fuzz_set set || status=1 ;;
    fuzz_run_file)
      build fuzz_run_file "$root/engine/io/run_reader.cpp" "$root/engine/io/run_folder_lock.cpp" -- "${hdf5[@]}"
      # The seed: a real run.h5 of a tiny cut (a few frames, every group the writer makes).
      seed_dir="$out/seed-run"
      if [ ! -s "$seed_dir/run.h5" ] || [ "$chipdem" -nt "$seed_dir/run.h5" ]; then
        "$chipdem" run --preset preview --threads 1 --set cut.cut_length_mm=0.004 --set output.frame_interval_us=0.5 \
          --out "$seed_dir" --overwrite -q > /dev/null
      fi
      # Its scratch file (the copy the HDF5 API changes) in memory where /dev/shm is.
      scratch=$(mktemp -d "$( [ -w /dev/shm ] && echo /dev/shm || echo "$out")/chipdem-fuzz.XXXXXX")
      CHIPDEM_FUZZ_RUN_FILE="$seed_dir/run.h5" TMPDIR="$scratch" fuzz fuzz_run_file run || status=1
      rm -rf "$scratch" ;;
    *) echo "unknown target $t"; status=1 ;;
  esac
done
exit $status
