# bench/performance-report's table from kept benchmark outputs (--from): the figures it reads
# out of each benchmark's text, the goals it judges met, and its rows when outputs are missing
# or LAMMPS gives other physics. The sample is a real run of the whole report (session 9), with
# block.txt from session 12 (the block kernels' benchmark, added then) and, at the end of
# pairs-default.txt, the phase profile that chipdem_bench_thread_pairs prints since session 13.
# $1: the source tree, $2: a scratch folder.
SOURCE=$1
# The CLI tests' helpers (fail, finish) and scratch folder; no chipdem binary is needed here.
source "$SOURCE/tests/cli/common.sh" "" "$2"
report() { bash "$SOURCE/bench/performance-report" --from "$1" > "$WORK/table.md" 2> "$WORK/err.txt"; }

sample="$SOURCE/tests/bench/performance-report-sample"
report "$sample" || fail "the sample's table: exit $?"
table_has "measured 2026-12-14 14:04 UTC" "the date of the measurement"
table_has "10044 discs, 1 worker(s): 1.75x; 10044 discs, 2 worker(s): 1.77x; 99960 discs, 1 worker(s): 2.20x; 99960 discs, 2 worker(s): 1.83x | yes" "LAMMPS ratios"
table_has "368 B at 10^5, 324 B at 10^6 | yes" "memory per disc"
table_has "79.8 / 94.8 / 83.9 ns (the largest at +19 %; the faster of 2 run(s) each) | yes" "cost per particle-step"
table_has "far cores: 1.58x (5 rounds; 2 threads / 2 copies 0.80); near cores: no round | far: no, near: ?" "two threads, default"
table_has "far cores: 1.81x (5 rounds; 2 threads / 2 copies 0.91); near cores: no round | far: yes" "two threads, fine"
table_has "1.86x (83.9 ns on 1 thread" "two threads, 10^6 discs"
table_has "587 B per particle-step" "the step's traffic"
table_has "48.8 GB/s on 1 thread, 92.1 on 2; the step draws 14 % on 1 thread, 14 % on 2 | no" "share of the bandwidth"
table_has "7.18509 ns per bond: 21.5 ns per particle-step at 3.00 bonds per disc; the whole step's traffic at 1 thread's bandwidth takes 12.0 ns" "the block kernels' floor"
table_has "waits at the barriers 6.6 / 3.6 us per step (threads 0 / 1), late gather 0.0 / 1.9 us; the team spends +28.37 us a step beyond one thread's 111.5 (both threads summed) | - |" "the two threads' phase profile"
rows=$(grep -c '^| [a-z]' "$WORK/table.md")
[ "$rows" -eq 11 ] || fail "the sample's table has $rows rows, expected 11 (the header, 8 goals, the team's profile and the kernels' floor)"

# Outputs missing: every row still there, its figure and verdict unknown, not judged.
partial="$WORK/partial"
cp -r "$sample" "$partial"
rm "$partial/lammps.txt" "$partial/traffic-totals.txt" "$partial/pairs-fine.txt" "$partial/block.txt"
report "$partial" || fail "the table without some outputs: exit $?"
table_has "| no result | ? |" "LAMMPS without its output"
table_has "? B per particle-step" "the traffic without its output"
table_has "? ns per bond: ? ns per particle-step; the whole step's traffic at 1 thread's bandwidth takes ? ns" "the kernels without their output"
table_has "far cores: no result; near cores: no result | far: ?, near: ?" "fine without its output"
table_has "368 B at 10^5, 324 B at 10^6 | yes" "the rows whose outputs are there"

# A thread_pairs output from before the phase profile: the row says so.
older="$WORK/older"
cp -r "$sample" "$older"
sed -i '/^phase profile/,$d' "$older/pairs-default.txt"
report "$older" || fail "the table without the phase profile: exit $?"
table_has "no profile (a benchmark output from before session 13) | - |" "the team's row without the profile"

# Two runs on 2 threads at 10^6 discs: the faster one is the figure, as on 1 thread.
twice="$WORK/twice"
cp -r "$sample" "$twice"
sed 's/45.1 ns\/particle-step/52.7 ns\/particle-step/' "$sample/scaling-1000000-2.txt" >> "$twice/scaling-1000000-2.txt"
report "$twice" || fail "the table with two runs on 2 threads: exit $?"
table_has "/ 45.1 ns on 2, the faster of 2 run(s)) | yes" "the faster of two runs on 2 threads"

# LAMMPS's physics differ at one size: no ratio claimed there, so the goal is not met.
differ="$WORK/differ"
cp -r "$sample" "$differ"
sed -i 's/| 2.20 |$/| n\/a (physics differ) |/' "$differ/lammps.txt"
report "$differ" || fail "the table with other physics: exit $?"
table_has "99960 discs, 1 worker(s): n/a (physics differ);" "the case with other physics"
grep -F "granular packing" "$WORK/table.md" | grep -qF "| no |" || fail "other physics still judged as met"

# A folder that no run of the report kept is refused.
mkdir -p "$WORK/empty"
if bash "$SOURCE/bench/performance-report" --from "$WORK/empty" > /dev/null 2> "$WORK/err.txt"; then
  fail "a folder without settings.txt accepted"
fi
grep -q "no settings.txt" "$WORK/err.txt" || fail "the refusal does not say why: $(cat "$WORK/err.txt")"

finish
