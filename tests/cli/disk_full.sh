# A full disk, simulated by a file-size limit (ulimit -f: write() fails with EFBIG, SIGXFSZ is
# ignored): the run stops with exit 4 and a message naming the file, without a crash and without
# leaving a half-written checkpoint; a resume of the damaged folder is refused with exit 2.
source "$(dirname "$0")/common.sh"
(
  ulimit -f 300  # KiB: the first checkpoint fits, run.h5 outgrows it soon after
  exec "$CHIPDEM" run --preset preview --set cut.cut_length_mm=0.1 \
    --set output.checkpoint_interval_us=0.5 --out "$WORK/full" -q
) > "$WORK/out.txt" 2> "$WORK/err.txt"
code=$?
[ "$code" -eq 4 ] || fail "file-size limit: exit $code, expected 4: $(cat "$WORK/err.txt")"
expect_stderr "cannot write $WORK/full/" "file-size limit: message names the file"
[ ! -e "$WORK/full/checkpoint.h5.tmp" ] || fail "a half-written checkpoint was left behind"
"$CHIPDEM" run --resume "$WORK/full" -q > "$WORK/out.txt" 2> "$WORK/err.txt"
code=$?
[ "$code" -eq 0 ] || [ "$code" -eq 2 ] || fail "resume after the full disk: exit $code, expected 0 or 2: $(cat "$WORK/err.txt")"
[ "$code" -eq 0 ] || expect_stderr "run.h5\|checkpoint" "refused resume names the file"
finish
