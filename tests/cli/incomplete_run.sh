# render and plot of an incomplete run (killed before its end, or interrupted) say so in a
# warning line and a label on the frames and plots ("incomplete run: killed at t = ... us"), and
# exit 0.
source "$(dirname "$0")/common.sh"
K=$WORK/killed
"$CHIPDEM" run --preset preview --out "$K" -q & pid=$!
for _ in $(seq 1 200); do [ -e "$K/run.h5" ] && break; sleep 0.05; done
sleep 0.5
kill -KILL "$pid"
wait "$pid" 2> /dev/null
expect_exit 0 "render of a killed run" -- "$CHIPDEM" render "$K/run.h5" --out "$WORK/kf" --frames 0 --size 64x36
expect_stderr "warning: $K/run.h5 is an incomplete run: it has no /summary" "render of a killed run: warning"
expect_exit 0 "plot of a killed run" -- "$CHIPDEM" plot "$K/run.h5" --out "$WORK/kp"
expect_stderr "is an incomplete run" "plot of a killed run: warning"
expect_stderr 'labelled "incomplete run: killed at t = ' "plot of a killed run: its label"
head -1 "$WORK/kp/forces.csv" | grep -q "^# incomplete run: killed at t = [0-9.]* us$" ||
  fail "forces.csv of a killed run does not carry its label: $(head -1 "$WORK/kp/forces.csv")"

I=$WORK/interrupted
"$CHIPDEM" run --preset preview --out "$I" -q & pid=$!
for _ in $(seq 1 200); do [ -e "$I/run.h5" ] && break; sleep 0.05; done
sleep 0.5
kill -INT "$pid"
wait "$pid"
expect_exit 0 "plot of an interrupted run" -- "$CHIPDEM" plot "$I/run.h5" --out "$WORK/ip"
expect_stderr "is an incomplete run: its run was interrupted" "plot of an interrupted run: warning"
head -1 "$WORK/ip/forces.csv" | grep -q "^# incomplete run: interrupted at t = [0-9.]* us$" ||
  fail "forces.csv of an interrupted run does not carry its label: $(head -1 "$WORK/ip/forces.csv")"

R=$WORK/complete
"$CHIPDEM" run --preset preview --set cut.cut_length_mm=0.01 --out "$R" -q || fail "a short run failed"
expect_exit 0 "plot of a complete run" -- "$CHIPDEM" plot "$R/run.h5" --out "$WORK/rp"
grep -q "incomplete" "$WORK/err.txt" && fail "a complete run is called incomplete: $(cat "$WORK/err.txt")"
grep -q "incomplete" "$WORK/rp/forces.csv" && fail "a complete run's forces.csv is labelled incomplete"
finish
