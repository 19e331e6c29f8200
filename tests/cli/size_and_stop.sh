# Sizes: the run says how big it is before its first step (also when not on a terminal), refuses
# a scene above the limits (exit 2, with the numbers) unless --allow-large, and refuses what no
# run can hold naming the value. Signals: one during the setup stops it within a second (exit
# 130, a message, no lock file left).
source "$(dirname "$0")/common.sh"
expect_exit 2 "cut length 1e308" -- "$CHIPDEM" run --set cut.cut_length_mm=1e308 --out "$WORK/huge"
expect_stderr "cut.cut_length_mm = 1e+308 is too large" "1e308: names the value as too large"
[ ! -e "$WORK/huge/run.h5" ] || fail "1e308: a run.h5 was written"

expect_exit 2 "cut length 300 mm" -- timeout 60 "$CHIPDEM" run --preset preview --set cut.cut_length_mm=300 --out "$WORK/long"
for word in "discs" "bonds" "steps" "estimated wall time" "steps above" "--allow-large" "cut.cut_length_mm"; do
  expect_stderr "$word" "cut length 300 mm: refusal says $word"
done
[ ! -e "$WORK/long/run.h5" ] || fail "cut length 300 mm: a run.h5 was written"
[ ! -e "$WORK/long/.chipdem.lock" ] || fail "cut length 300 mm: lock file left"

expect_exit 2 "margin below the cut 1e9 mm" -- timeout 20 "$CHIPDEM" run --preset preview --threads 1 \
  --set specimen.margin_below_cut_mm=1e9 --out "$WORK/deep"
expect_stderr "specimen.margin_below_cut_mm = 1e+09 is too large" "1e9 mm: names the value"

# The size line goes to stdout when it is a file.
expect_exit 0 "a short run" -- "$CHIPDEM" run --preset preview --set cut.cut_length_mm=0.01 --out "$WORK/short"
grep -Eq "^[0-9,]+ discs, [0-9,]+ bonds, [0-9,]+ steps, about .* of memory, estimated wall time" "$WORK/out.txt" ||
  fail "no size line before the steps: $(head -3 "$WORK/out.txt")"

# SIGINT while the workpiece of 2.6e5 discs is built (setup takes seconds): exit 130 within a second.
B=$WORK/big
"$CHIPDEM" run --preset preview --set specimen.margin_below_cut_mm=100 --allow-large --out "$B" \
  > "$WORK/big.out" 2> "$WORK/big.err" & pid=$!
for _ in $(seq 1 400); do [ -e "$B/.chipdem.lock" ] && break; sleep 0.01; done
sent=$(date +%s%N)
kill -INT "$pid"
wait "$pid"
code=$?
ms=$((($(date +%s%N) - sent) / 1000000))
[ "$code" -eq 130 ] || fail "SIGINT during setup: exit $code, expected 130: $(cat "$WORK/big.err")"
[ "$ms" -le 1000 ] || fail "SIGINT during setup: answered after $ms ms"
grep -q "interrupted while preparing the run" "$WORK/big.err" || fail "SIGINT during setup: message: $(cat "$WORK/big.err")"
grep -q "discs, " "$WORK/big.out" && fail "SIGINT during setup came after it (test too fast to check): $(cat "$WORK/big.out")"
[ ! -e "$B/.chipdem.lock" ] || fail "SIGINT during setup: lock file left"

# A second signal stops at once, with a message, and leaves no lock file.
"$CHIPDEM" run --preset preview --out "$WORK/twice" > /dev/null 2> "$WORK/twice.err" & pid=$!
for _ in $(seq 1 400); do [ -e "$WORK/twice/run.h5" ] && break; sleep 0.05; done
sleep 0.5
kill -INT "$pid"; kill -TERM "$pid"
wait "$pid"
code=$?
[ "$code" -eq 130 ] || fail "two signals: exit $code, expected 130"
[ ! -e "$WORK/twice/.chipdem.lock" ] || fail "two signals: lock file left"
finish
