#!/bin/bash
# Fault campaign (docs/reliability.md): kills `chipdem run`, `chipdem render` and `chipdem study`
# at N random moments each, with SIGINT, SIGTERM or SIGKILL chosen at random, then resumes or
# reruns them and checks that the result equals the uninterrupted one bit for bit:
#   run     the run is killed (and its first resume, half of the time, killed again); then
#           `run --resume` (or a fresh run with --overwrite where no checkpoint was written)
#           until it completes; its run.h5 must have the reference's digest (chipdem_run_digest).
#   render  every frame a killed render left is the reference's PNG byte for byte; a rerun into
#           the same folder gives exactly the reference's files.
#   study   no case process outlives its killed study; rerunning the study completes every case,
#           each case's run.h5 has the reference's digest and summary.csv equals the reference's
#           (without its wall and CPU time columns).
# SIGINT and SIGTERM must end the process within 2 s with exit 130 (or 0 had it just finished).
# The kill moments are uniform over the uninterrupted command's wall time (setup included);
# the random choices are seeded (SEED), so a campaign repeats.
# Usage: scripts/kill_resume_trials.sh CHIPDEM DIGEST WORKDIR [N=20] [SEED=1] [PARTS="run render study"]
# (DIGEST: build/tests/cli/chipdem_run_digest.) Exit 0 when every trial gave the reference.
set -u
C=${1:?chipdem executable}; D=${2:?chipdem_run_digest executable}; W=${3:?scratch folder}
N=${4:-20}; SEED=${5:-1}; PARTS=${6:-"run render study"}
RANDOM=$SEED
rm -rf "$W" && mkdir -p "$W"
SIGNALS=(INT TERM KILL)
S=(--preset preview --threads 1 --set cut.cut_length_mm=0.01 --set output.checkpoint_interval_us=0.05
   --set output.frame_interval_us=0.2)
bad=0
problem() { echo "FAIL: $*"; bad=$((bad + 1)); }
now_ms() { date +%s%3N; }
# sleep a random share of MS milliseconds
random_sleep() { sleep "$(awk -v ms="$1" -v r=$((RANDOM % 1000)) 'BEGIN { printf "%.3f", ms * r / 1000 / 1000 }')"; }
# sends SIG to PID and waits (exit code in $code); complains when INT/TERM is not answered in 2 s
# with exit 130. A process that does not catch the signal yet (its SigCgt in /proc, read just
# before the signal: the first tenth of a second, while the dynamic loader maps chipdem's
# libraries and before any of its code runs) may end by the default action (exit 143 for
# SIGTERM); those are counted apart.
early=0
killed9=0  # a SIGKILL was sent (its lock file may stay, unheld: docs/reliability.md)
stop() {  # PID SIG WHAT
  local pid=$1 sig=$2 what=$3 mask caught=1 bit
  bit=$([ "$sig" = INT ] && echo 2 || echo 15)
  mask=$(awk '/^SigCgt:/ { print $2 }' "/proc/$pid/status" 2> /dev/null)
  [ -n "$mask" ] && caught=$(((0x$mask >> (bit - 1)) & 1))
  kill -"$sig" "$pid" 2> /dev/null
  sent[$sig]=$((sent[$sig] + 1))
  [ "$sig" = KILL ] && killed9=1
  if [ "$sig" != KILL ]; then
    for _ in $(seq 1 40); do kill -0 "$pid" 2> /dev/null || break; sleep 0.05; done
    if kill -0 "$pid" 2> /dev/null; then problem "$what: SIG$sig not answered within 2 s"; kill -KILL "$pid"; fi
  fi
  wait "$pid" 2> /dev/null
  code=$?
  if [ "$sig" != KILL ] && [ "$caught" = 0 ] && [ "$code" != 0 ]; then early=$((early + 1)); return; fi
  case $sig:$code in
    INT:130 | TERM:130 | KILL:137 | *:0) ;;
    *) problem "$what: exit $code after SIG$sig" ;;
  esac
}
stats=()
declare -A sent=([INT]=0 [TERM]=0 [KILL]=0)

if [[ " $PARTS " == *" run "* ]]; then
  t0=$(now_ms)
  "$C" run "${S[@]}" --out "$W/run-ref" -q || { echo "the reference run failed"; exit 1; }
  T=$(($(now_ms) - t0))
  "$D" "$W/run-ref/run.h5" > "$W/run-ref.digest"
  resumed=0; rerun=0; finished=0
  for n in $(seq 1 "$N"); do
    d=$W/run$n sig=${SIGNALS[RANDOM % 3]} killed9=0
    "$C" run "${S[@]}" --out "$d" -q 2> "$d.err" & pid=$!
    random_sleep $((T * 11 / 10))
    stop "$pid" "$sig" "run trial $n"
    [ "$code" = 0 ] && finished=$((finished + 1))
    for attempt in 1 2 3 4; do
      if [ -e "$d/checkpoint.h5" ]; then
        "$C" run --resume "$d" -q 2>> "$d.err" & pid=$!
        [ $attempt = 1 ] && resumed=$((resumed + 1))
      elif [ -e "$d/run.h5" ] && [ "$("$D" "$d/run.h5" 2> /dev/null | sed -n 's/^status //p')" = completed ]; then
        break
      else
        "$C" run "${S[@]}" --out "$d" --overwrite -q 2>> "$d.err" & pid=$!
        [ $attempt = 1 ] && rerun=$((rerun + 1))
      fi
      if [ $attempt = 1 ] && [ $((RANDOM % 2)) = 0 ]; then
        stop "$pid" "${SIGNALS[RANDOM % 3]}" "run trial $n, resume"
        continue
      fi
      wait "$pid" || { problem "run trial $n: resume or rerun failed: $(tail -2 "$d.err")"; break; }
    done
    "$D" "$d/run.h5" > "$d.digest" 2>&1
    cmp -s "$W/run-ref.digest" "$d.digest" ||
      problem "run trial $n (SIG$sig): differs from the uninterrupted run: $(diff "$W/run-ref.digest" "$d.digest" | head -4 | tr '\n' ' ')"
    [ -e "$d/checkpoint.h5" ] && problem "run trial $n: the completed run left its checkpoint"
    # Only a SIGKILL may leave the lock file (a run killed after its last write and found
    # completed is not run again), and then no process may hold it.
    if [ -e "$d/.chipdem.lock" ]; then
      if [ "$killed9" = 0 ]; then problem "run trial $n: the lock file outlived the run"
      elif ! flock -n "$d/.chipdem.lock" true; then problem "run trial $n: its lock is still held"; fi
    fi
  done
  stats+=("run: $N kills (reference ${T} ms): $resumed resumed from a checkpoint, $rerun rerun (killed before the first checkpoint), $finished finished before the signal")
fi

if [[ " $PARTS " == *" render "* ]]; then
  [ -e "$W/run-ref/run.h5" ] || "$C" run "${S[@]}" --out "$W/run-ref" -q
  R=(--size 320x180 --color damage)
  t0=$(now_ms)
  "$C" render "$W/run-ref/run.h5" --out "$W/render-ref" "${R[@]}" > /dev/null || { echo "the reference render failed"; exit 1; }
  T=$(($(now_ms) - t0))
  ls "$W/render-ref" > "$W/render-ref.files"
  partial=0 none=0 some=0 all=0
  for n in $(seq 1 "$N"); do
    d=$W/render$n sig=${SIGNALS[RANDOM % 3]}
    "$C" render "$W/run-ref/run.h5" --out "$d" "${R[@]}" > /dev/null 2> "$d.err" & pid=$!
    random_sleep $((T * 11 / 10))
    stop "$pid" "$sig" "render trial $n"
    left=$(ls "$d"/*.png 2> /dev/null | wc -l)
    if [ "$left" = 0 ]; then none=$((none + 1)); elif [ "$left" -lt "$(grep -c png "$W/render-ref.files")" ]; then some=$((some + 1)); else all=$((all + 1)); fi
    for f in "$d"/*.png; do
      [ -e "$f" ] || continue
      partial=$((partial + 1))
      cmp -s "$f" "$W/render-ref/$(basename "$f")" || problem "render trial $n (SIG$sig): $(basename "$f") is not the reference's (truncated?)"
    done
    "$C" render "$W/run-ref/run.h5" --out "$d" "${R[@]}" > /dev/null 2>> "$d.err" || problem "render trial $n: the rerun failed: $(tail -2 "$d.err")"
    ls "$d" | cmp -s - "$W/render-ref.files" || problem "render trial $n: the rerun's files are not the reference's: $(ls "$d" | diff - "$W/render-ref.files" | head -3 | tr '\n' ' ')"
    for f in "$W/render-ref"/*.png; do
      cmp -s "$f" "$d/$(basename "$f")" || { problem "render trial $n: the rerun's $(basename "$f") differs"; break; }
    done
  done
  stats+=("render: $N kills (reference ${T} ms, $(wc -l < "$W/render-ref.files") frames): $none before the first frame, $some with part of the frames written, $all after the last; $partial frames left by the killed renders, each the reference's byte for byte")
fi

if [[ " $PARTS " == *" study "* ]]; then
  cat > "$W/st.toml" <<'TOML'
name = "kill-campaign"
preset = "preview"
combine = "grid"
[overrides]
"cut.cut_length_mm" = 0.01
"output.checkpoint_interval_us" = 0.05
[[axis]]
key = "specimen.fibre_orientation_deg"
values = [0, 90]
TOML
  # summary.csv without the columns that time the machine
  declare -A at_kill=()
  untimed() { awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i !~ /(wall|cpu)_time_s|particle_steps_per_s/) keep[i] = 1 }
                       { s = ""; for (i = 1; i <= NF; i++) if (i in keep) s = s $i ","; print s }' "$1"; }
  t0=$(now_ms)
  "$C" study "$W/st.toml" --out "$W/study-ref" --jobs 2 > /dev/null 2>&1 || { echo "the reference study failed"; exit 1; }
  T=$(($(now_ms) - t0))
  untimed "$W/study-ref/summary.csv" > "$W/study-ref.summary"
  cases=$(($(wc -l < "$W/study-ref.summary") - 1))
  for c in "$W/study-ref/cases"/*/; do "$D" "$c/run.h5" > "$c/digest"; done
  for n in $(seq 1 "$N"); do
    d=$W/study$n sig=${SIGNALS[RANDOM % 3]}
    "$C" study "$W/st.toml" --out "$d" --jobs 2 > "$d.out" 2> "$d.err" & pid=$!
    random_sleep $((T * 11 / 10))
    stop "$pid" "$sig" "study trial $n"
    done_at_kill=$(ls "$d"/cases/*/run.h5 2> /dev/null | while read -r h; do "$D" "$h" 2> /dev/null | grep -c "^status completed"; done | grep -c 1)
    at_kill[$done_at_kill]=$((${at_kill[$done_at_kill]:-0} + 1))
    for p in "$d"/cases/*/running.pid; do
      [ -e "$p" ] || continue
      case_pid=$(cat "$p" 2> /dev/null)
      for _ in $(seq 1 60); do
        [ -n "$case_pid" ] && state=$(ps -o stat= -p "$case_pid" 2> /dev/null) && [ "${state#Z}" = "$state" ] || break
        sleep 0.05
      done
      [ -n "$case_pid" ] && state=$(ps -o stat= -p "$case_pid" 2> /dev/null) && [ "${state#Z}" = "$state" ] &&
        problem "study trial $n (SIG$sig): case process $case_pid outlived its study by 3 s"
    done
    for attempt in 1 2 3; do
      "$C" study "$W/st.toml" --out "$d" --jobs 2 >> "$d.out" 2>> "$d.err" && break
      [ $attempt = 3 ] && problem "study trial $n: the rerun failed 3 times: $(tail -2 "$d.err")"
    done
    untimed "$d/summary.csv" | cmp -s - "$W/study-ref.summary" ||
      problem "study trial $n (SIG$sig): summary.csv differs: $(untimed "$d/summary.csv" | diff - "$W/study-ref.summary" | head -3 | tr '\n' ' ')"
    for c in "$W/study-ref/cases"/*/; do
      id=$(basename "$c")
      "$D" "$d/cases/$id/run.h5" 2>&1 | cmp -s - "$c/digest" || problem "study trial $n: case $id differs from the reference's"
    done
  done
  split=""
  for k in $(seq 0 "$cases"); do split+=" ${at_kill[$k]:-0} with $k completed,"; done
  stats+=("study: $N kills (reference ${T} ms, $cases cases):${split%,} at the kill; every case completed and equal after the rerun")
fi

for s in "${stats[@]}"; do echo "$s"; done
echo "signals sent: SIGINT ${sent[INT]}, SIGTERM ${sent[TERM]}, SIGKILL ${sent[KILL]}; of the SIGINTs and SIGTERMs, $early reached a process that did not catch them yet (the dynamic loader's time)"
if [ "$bad" -eq 0 ]; then echo "kill campaign (seed $SEED): every trial gave the uninterrupted result bit for bit"; exit 0; fi
echo "kill campaign (seed $SEED): $bad problem(s)"; exit 1
