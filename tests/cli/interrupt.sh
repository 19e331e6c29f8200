# SIGINT: the run finishes its step, closes run.h5 with status "interrupted", exits 130, and
# the file stays readable (chipdem plot reads it back).
source "$(dirname "$0")/common.sh"
"$CHIPDEM" run --preset preview --out "$WORK/run" > "$WORK/out.txt" 2> "$WORK/err.txt" &
pid=$!
for _ in $(seq 1 100); do [ -e "$WORK/run/run.h5" ] && break; sleep 0.1; done
sleep 1.5
kill -INT "$pid"
wait "$pid"
code=$?
[ "$code" -eq 130 ] || fail "interrupted run exited $code, expected 130: $(cat "$WORK/err.txt")"
grep -q "status: interrupted" "$WORK/out.txt" || fail "summary does not say interrupted: $(cat "$WORK/out.txt")"
expect_exit 0 "plot of an interrupted run" -- "$CHIPDEM" plot "$WORK/run/run.h5" --out "$WORK/plots"
[ -s "$WORK/plots/forces.csv" ] || fail "no forces.csv from the interrupted run"
[ -s "$WORK/run/run.xdmf" ] || fail "no run.xdmf after the interruption"
finish
