# SIGINT: the run finishes its step, closes run.h5 with status "interrupted", exits 130, and
# the file stays readable (chipdem plot reads it back).
source "$(dirname "$0")/common.sh"

# interrupt_run NAME ARGS...: `chipdem run ARGS --out $WORK/NAME`, SIGINT 1.5 s after run.h5
# appears; its exit code in $code, its outputs in $WORK/NAME.out and .err.
interrupt_run() {
  local name=$1
  shift
  "$CHIPDEM" run "$@" --out "$WORK/$name" > "$WORK/$name.out" 2> "$WORK/$name.err" &
  local pid=$!
  for _ in $(seq 1 100); do [ -e "$WORK/$name/run.h5" ] && break; sleep 0.1; done
  sleep 1.5
  kill -INT "$pid"
  wait "$pid"
  code=$?
}

interrupt_run run --preset preview
[ "$code" -eq 130 ] || fail "interrupted run exited $code, expected 130: $(cat "$WORK/run.err")"
grep -q "status: interrupted" "$WORK/run.out" || fail "summary does not say interrupted: $(cat "$WORK/run.out")"
expect_exit 0 "plot of an interrupted run" -- "$CHIPDEM" plot "$WORK/run/run.h5" --out "$WORK/plots"
[ -s "$WORK/plots/forces.csv" ] || fail "no forces.csv from the interrupted run"
[ -s "$WORK/run/run.xdmf" ] || fail "no run.xdmf after the interruption"

# With --phase-times: the table on the terminal and a whole phase_times.csv (a header and the
# twelve phases of each thread), also when the run is interrupted.
interrupt_run timed --preset preview --phase-times
[ "$code" -eq 130 ] || fail "interrupted run --phase-times exited $code, expected 130: $(cat "$WORK/timed.err")"
grep -q "time per step by phase" "$WORK/timed.out" || fail "no phase table: $(cat "$WORK/timed.out")"
csv="$WORK/timed/phase_times.csv"
if [ -s "$csv" ]; then
  [ "$(head -1 "$csv")" = "phase,thread,seconds,us_per_step,share_percent" ] || fail "phase_times.csv header: $(head -1 "$csv")"
  rows=$(($(wc -l < "$csv") - 1))
  [ "$rows" -gt 0 ] && [ $((rows % 12)) -eq 0 ] || fail "phase_times.csv has $rows rows, not 12 per thread"
  grep -q "^bonds,0," "$csv" || fail "phase_times.csv lacks thread 0's bonds: $(cat "$csv")"
else
  fail "no phase_times.csv after the interrupted run: $(ls "$WORK/timed")"
fi
[ ! -e "$csv.tmp" ] || fail "phase_times.csv.tmp left behind"

# With --render: the stop covers the frames (none drawn), and the message says how to draw them.
interrupt_run rendered --preset preview --render
[ "$code" -eq 130 ] || fail "interrupted run --render exited $code, expected 130: $(cat "$WORK/rendered.err")"
grep -q "frames not rendered (chipdem render" "$WORK/rendered.err" || fail "no word on the frames: $(cat "$WORK/rendered.err")"
[ ! -e "$WORK/rendered/frames" ] || fail "frames drawn after the interruption: $(ls "$WORK/rendered/frames" | head -3)"
finish
