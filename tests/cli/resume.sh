# Checkpoint and restart from the command line: SIGINT writes a checkpoint and exits 130,
# kill -9 leaves the last checkpoint and run.h5 readable; `run --resume DIR` completes both, and
# the force series equal those of the same run uninterrupted.
source "$(dirname "$0")/common.sh"
SCENE=(--preset preview --set cut.cut_length_mm=0.1 --set output.checkpoint_interval_us=0.5)
"$CHIPDEM" run "${SCENE[@]}" --out "$WORK/ref" -q || fail "reference run failed"
[ ! -e "$WORK/ref/checkpoint.h5" ] || fail "a completed run left its checkpoint"
expect_exit 0 "plot the reference" -- "$CHIPDEM" plot "$WORK/ref/run.h5" --out "$WORK/ref_plots"

# start_run NAME [ARGS]: runs the scene into $WORK/NAME in the background, waits for a checkpoint.
start_run() {
  "$CHIPDEM" run "${SCENE[@]}" "${@:2}" --out "$WORK/$1" > "$WORK/$1.out" 2> "$WORK/$1.err" &
  pid=$!
  for _ in $(seq 1 200); do [ -e "$WORK/$1/checkpoint.h5" ] && break; sleep 0.05; done
  [ -e "$WORK/$1/checkpoint.h5" ] || fail "$1: no checkpoint written"
}
# resume_and_compare NAME
resume_and_compare() {
  expect_exit 0 "$1: resume" -- "$CHIPDEM" run --resume "$WORK/$1"
  grep -q "resuming from" "$WORK/out.txt" || fail "$1: resume does not say where it starts: $(cat "$WORK/out.txt")"
  grep -q "status: completed" "$WORK/out.txt" || fail "$1: resumed run did not complete: $(cat "$WORK/out.txt")"
  expect_exit 0 "$1: plot the resumed run" -- "$CHIPDEM" plot "$WORK/$1/run.h5" --out "$WORK/$1_plots"
  cmp -s "$WORK/ref_plots/forces.csv" "$WORK/$1_plots/forces.csv" ||
    fail "$1: forces after resume differ from the uninterrupted run: $(diff "$WORK/ref_plots/forces.csv" "$WORK/$1_plots/forces.csv" | head -5)"
}

# SIGINT: finishes the step, writes a checkpoint, exits 130.
start_run int
sleep 0.2
kill -INT "$pid"
wait "$pid"
code=$?
[ "$code" -eq 130 ] || fail "SIGINT: exit $code, expected 130: $(cat "$WORK/int.err")"
grep -q "status: interrupted" "$WORK/int.out" || fail "SIGINT: summary does not say interrupted"
grep -q -- "--resume" "$WORK/int.out" || fail "SIGINT: the message does not say how to resume"
[ -e "$WORK/int/checkpoint.h5" ] || fail "SIGINT: no checkpoint"
resume_and_compare int

# kill -9: no chance to clean up; the previous checkpoint and run.h5 must still serve.
start_run kill
sleep 0.2
kill -KILL "$pid"
wait "$pid" 2> /dev/null
[ ! -e "$WORK/kill/checkpoint.h5.tmp" ] || echo "note: kill -9 hit a checkpoint being written (the previous one stays)"
expect_exit 0 "kill -9: run.h5 readable" -- "$CHIPDEM" plot "$WORK/kill/run.h5" --out "$WORK/kill_before"
resume_and_compare kill

# Wall-clock checkpoints only (the interval keys do not change the physics); a second run into
# the same folder meanwhile is refused and damages nothing.
start_run wall --set output.checkpoint_interval_us=0 --set output.checkpoint_interval_wall_s=0.02
expect_exit 4 "second run into a busy folder" -- "$CHIPDEM" run "${SCENE[@]}" --out "$WORK/wall"
expect_stderr "another chipdem run" "second run: message"
sleep 0.2
kill -KILL "$pid"
wait "$pid" 2> /dev/null
resume_and_compare wall
finish
