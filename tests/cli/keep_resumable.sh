# A fresh run into a folder holding an interrupted run and its checkpoint is refused (exit 2,
# naming `chipdem run --resume DIR` and --overwrite) and changes nothing: the run still resumes.
# --overwrite starts afresh.
source "$(dirname "$0")/common.sh"
SCENE=(--preset preview --set cut.cut_length_mm=0.05 --set output.checkpoint_interval_us=0.2)
D=$WORK/run
"$CHIPDEM" run "${SCENE[@]}" --out "$D" -q & pid=$!
for _ in $(seq 1 200); do [ -e "$D/checkpoint.h5" ] && break; sleep 0.05; done
kill -TERM "$pid"
wait "$pid"
code=$?
[ "$code" -eq 130 ] || fail "SIGTERM: exit $code, expected 130"
[ -e "$D/checkpoint.h5" ] || fail "no checkpoint after SIGTERM"
cp "$D/checkpoint.h5" "$WORK/saved.h5"

expect_exit 2 "fresh run over a resumable one" -- "$CHIPDEM" run "${SCENE[@]}" --out "$D"
expect_stderr "chipdem run --resume $D" "refusal names the resume command"
expect_stderr "--overwrite" "refusal names --overwrite"
cmp -s "$D/checkpoint.h5" "$WORK/saved.h5" || fail "the refused run changed the checkpoint"
expect_exit 2 "fresh run over a resumable one, other scene" -- "$CHIPDEM" run --preset preview --out "$D"
[ ! -e "$D/.chipdem.lock" ] || fail "a refused run left its lock file"

expect_exit 0 "resume after the refusals" -- "$CHIPDEM" run --resume "$D" -q
"$CHIPDEM" run "${SCENE[@]}" --out "$D" -q & pid=$!
for _ in $(seq 1 200); do [ -e "$D/checkpoint.h5" ] && break; sleep 0.05; done
kill -TERM "$pid"
wait "$pid"
expect_exit 0 "--overwrite starts afresh" -- "$CHIPDEM" run "${SCENE[@]}" --out "$D" --overwrite -q
[ ! -e "$D/checkpoint.h5" ] || fail "--overwrite: the completed run left a checkpoint"
[ ! -e "$D/.chipdem.lock" ] || fail "a completed run left its lock file"
finish
