# A study killed with kill -9 takes its case processes with it (each gets SIGTERM, checkpoints
# and exits), and a restarted study never touches a case folder whose lock a live process holds:
# it waits for it, then continues the case from its checkpoint.
source "$(dirname "$0")/common.sh"
cat > "$WORK/st.toml" <<'TOML'
name = "orphans"
preset = "preview"
combine = "grid"
[overrides]
"cut.cut_length_mm" = 0.3
"output.checkpoint_interval_us" = 0.5
[[axis]]
key = "specimen.fibre_orientation_deg"
values = [0, 90]
TOML
S=$WORK/stk
C0=$S/cases/$("$CHIPDEM" study "$WORK/st.toml" --list-cases | head -1)
"$CHIPDEM" study "$WORK/st.toml" --out "$S" --jobs 1 > /dev/null 2>&1 & study=$!
for _ in $(seq 1 400); do [ -e "$C0/checkpoint.h5" ] && break; sleep 0.05; done
[ -e "$C0/checkpoint.h5" ] || fail "the first case wrote no checkpoint"
case_pid=$(cat "$C0/running.pid")
kill -KILL "$study"
wait "$study" 2> /dev/null
alive() {  # a zombie waiting for its reaper counts as gone
  local state
  state=$(ps -o stat= -p "$1" 2> /dev/null) && [ "${state#Z}" = "$state" ]
}
for _ in $(seq 1 20); do alive "$case_pid" || break; sleep 0.05; done
if alive "$case_pid"; then
  fail "the case process $case_pid outlived its study by a second"
  kill -KILL "$case_pid"
fi
for _ in $(seq 1 40); do [ -e "$C0/.chipdem.lock" ] || break; sleep 0.05; done
[ ! -e "$C0/.chipdem.lock" ] || fail "the stopped case left its lock file"
[ -e "$C0/checkpoint.h5" ] || fail "the stopped case has no checkpoint"
cp "$C0/run.h5" "$WORK/saved_run.h5"

# A live process holds the case's lock for 2 s: the restarted study waits, touching nothing.
flock "$C0/.chipdem.lock" sleep 2 & holder=$!
sleep 0.2
"$CHIPDEM" study "$WORK/st.toml" --out "$S" --jobs 1 > "$WORK/restart.out" 2> "$WORK/restart.err" & study=$!
sleep 1.2
cmp -s "$C0/run.h5" "$WORK/saved_run.h5" || fail "the restarted study changed a locked case's run.h5"
[ -e "$C0/checkpoint.h5" ] || fail "the restarted study deleted a locked case's checkpoint"
wait "$holder"
wait "$study"
code=$?
[ "$code" -eq 0 ] || fail "restarted study: exit $code, expected 0: $(cat "$WORK/restart.err")"
grep -q "waiting for it" "$WORK/restart.err" || fail "the restarted study did not say it waits: $(cat "$WORK/restart.err")"
grep -q "completed" "$WORK/restart.out" || fail "restarted study: $(cat "$WORK/restart.out")"
finish
