#!/bin/bash
# kill -9 trials for docs/reliability.md: N times, start a preview cut, kill -9 it at a random
# moment, start --resume and kill -9 that too, then --resume to the end and compare forces.csv
# with an uninterrupted run. Usage: scripts/kill_resume_trials.sh CHIPDEM WORKDIR [N]
C=${1:?chipdem executable}; W=${2:?scratch folder}; N=${3:-20}
rm -rf "$W" && mkdir -p "$W"
S=(--preset preview --set cut.cut_length_mm=0.1 --set output.checkpoint_interval_us=0.1)
"$C" run "${S[@]}" --out "$W/ref" -q && "$C" plot "$W/ref/run.h5" --out "$W/refp" > /dev/null
ok=0; bad=0; early=0
for n in $(seq 1 "$N"); do
  d=$W/r$n
  "$C" run "${S[@]}" --out "$d" -q & pid=$!
  sleep 0.$((RANDOM % 9 + 1)); kill -KILL $pid 2> /dev/null; wait $pid 2> /dev/null
  [ -e "$d/checkpoint.h5" ] || { early=$((early + 1)); continue; }  # killed before the first one
  "$C" run --resume "$d" -q & pid=$!
  sleep 0.$((RANDOM % 5 + 1)); kill -KILL $pid 2> /dev/null; wait $pid 2> /dev/null
  if "$C" run --resume "$d" -q 2> "$d.err" && "$C" plot "$d/run.h5" --out "$d/p" > /dev/null &&
     cmp -s "$W/refp/forces.csv" "$d/p/forces.csv"; then ok=$((ok + 1)); else bad=$((bad + 1)); echo "trial $n: $(cat "$d.err")"; fi
done
echo "resumed identical: $ok, failed: $bad, killed before the first checkpoint: $early"
