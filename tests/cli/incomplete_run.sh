# render and plot of an incomplete run (killed before its end, or interrupted) say so in a
# warning line and exit 0.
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

I=$WORK/interrupted
"$CHIPDEM" run --preset preview --out "$I" -q & pid=$!
for _ in $(seq 1 200); do [ -e "$I/run.h5" ] && break; sleep 0.05; done
sleep 0.5
kill -INT "$pid"
wait "$pid"
expect_exit 0 "plot of an interrupted run" -- "$CHIPDEM" plot "$I/run.h5" --out "$WORK/ip"
expect_stderr "is an incomplete run: its run was interrupted" "plot of an interrupted run: warning"

R=$WORK/complete
"$CHIPDEM" run --preset preview --set cut.cut_length_mm=0.01 --out "$R" -q || fail "a short run failed"
expect_exit 0 "plot of a complete run" -- "$CHIPDEM" plot "$R/run.h5" --out "$WORK/rp"
grep -q "incomplete" "$WORK/err.txt" && fail "a complete run is called incomplete: $(cat "$WORK/err.txt")"
finish
