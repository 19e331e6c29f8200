# One answer for one fault in every command: an output path that cannot be a folder is exit 4;
# a render too large for the memory says how much it needs; counted options state their range;
# a run still being written is named as such; the lock file goes with its run.
source "$(dirname "$0")/common.sh"
SRC=$(cd "$(dirname "$0")/../.." && pwd)
R=$WORK/r
"$CHIPDEM" run --preset preview --set cut.cut_length_mm=0.02 --out "$R" -q || fail "a short run failed"
[ ! -e "$R/.chipdem.lock" ] || fail "a completed run left its lock file"
touch "$WORK/file"
expect_exit 4 "run into a file" -- "$CHIPDEM" run --preset preview --out "$WORK/file"
expect_exit 4 "render into a file" -- "$CHIPDEM" render "$R/run.h5" --out "$WORK/file"
expect_stderr "cannot create output folder" "render into a file: message"
expect_exit 4 "render below a file" -- "$CHIPDEM" render "$R/run.h5" --out "$WORK/file/sub"
expect_exit 4 "plot into a file" -- "$CHIPDEM" plot "$R/run.h5" --out "$WORK/file"
expect_exit 4 "study into a file" -- "$CHIPDEM" study "$SRC/share/studies/smoke.toml" --out "$WORK/file"
expect_exit 4 "compare into a file" -- "$CHIPDEM" compare "$R" "$R" --out "$WORK/file"
expect_exit 4 "validate into a file" -- "$CHIPDEM" validate --out "$WORK/file"
expect_exit 4 "calibrate into a file" -- timeout 60 "$CHIPDEM" calibrate --measure-only --resolution-um 14 --out "$WORK/file"

# 16384x16384 frames in 1.5 GB of address space.
( ulimit -v 1500000; "$CHIPDEM" render "$R/run.h5" --out "$WORK/big" --frames 0 --size 16384x16384 \
    > "$WORK/out.txt" 2> "$WORK/err.txt" ); code=$?
[ "$code" -eq 4 ] || fail "render beyond the memory: exit $code, expected 4: $(cat "$WORK/err.txt")"
expect_stderr "not enough memory to render 16384x16384 frames of .* it needs about .* GB" "render beyond the memory: message"
grep -q "bad_alloc" "$WORK/err.txt" && fail "render beyond the memory says bad_alloc"

for cmd in "run --preset preview --out $WORK/t --threads -1" "study $SRC/share/studies/smoke.toml --out $WORK/t --jobs -1" \
           "validate --out $WORK/t --jobs -1"; do
  # shellcheck disable=SC2086
  expect_exit 2 "$cmd" -- "$CHIPDEM" $cmd
  expect_stderr "an integer from 0 (" "$cmd: range"
  grep -q "e+308" "$WORK/err.txt" && fail "$cmd: the range names DBL_MAX: $(cat "$WORK/err.txt")"
done

# render and plot of a run in progress, then the run's end removes its lock file.
B=$WORK/busy
"$CHIPDEM" run --preset preview --out "$B" -q & pid=$!
for _ in $(seq 1 200); do [ -e "$B/run.h5" ] && break; sleep 0.05; done
sleep 0.3
expect_exit 2 "render of a run being written" -- "$CHIPDEM" render "$B/run.h5" --out "$WORK/bf"
expect_stderr "still being written (locked by chipdem process $pid" "render of a run being written: message"
expect_exit 2 "plot of a run being written" -- "$CHIPDEM" plot "$B/run.h5" --out "$WORK/bp"
expect_stderr "still being written" "plot of a run being written: message"
kill -INT "$pid"
wait "$pid"
[ ! -e "$B/.chipdem.lock" ] || fail "an interrupted run left its lock file"
finish
