# probes.target_standard_error from the command line: bad values are refused (exit 2) naming the
# file, line, key, value and range; a preview cut with a target stops early as a completed run
# and says why on the terminal; `chipdem study --set` takes the key for every case.
source "$(dirname "$0")/common.sh"
printf '[probes]\ntarget_standard_error = -0.1\n' > "$WORK/negative.toml"
expect_exit 2 "negative target" -- "$CHIPDEM" run "$WORK/negative.toml" --out "$WORK/o1"
expect_stderr "negative.toml:2" "negative target: location"
expect_stderr "probes.target_standard_error = -0.1" "negative target: key and value"
expect_stderr "\[0, 1)" "negative target: range"
expect_exit 2 "target of 1" -- "$CHIPDEM" run --set probes.target_standard_error=1 --out "$WORK/o2"
expect_stderr "probes.target_standard_error = 1" "target of 1: key and value"
expect_stderr "\[0, 1)" "target of 1: range"
printf '[probes]\ntarget_standard_error = "10 %%"\n' > "$WORK/text.toml"
expect_exit 2 "target not a number" -- "$CHIPDEM" run "$WORK/text.toml" --out "$WORK/o3"
expect_stderr "text.toml:2" "target not a number: location"
expect_stderr "probes.target_standard_error" "target not a number: key"
expect_exit 2 "--set target not a number" -- "$CHIPDEM" run --set probes.target_standard_error=ten --out "$WORK/o4"
expect_stderr "probes.target_standard_error" "--set target not a number: key"
[ ! -e "$WORK/o1" ] && [ ! -e "$WORK/o2/run.h5" ] || fail "a refused scene left output"

# 45 deg on preview: resolved to 50 % well before the 0.3 mm cut.
expect_exit 0 "a cut with a target" -- "$CHIPDEM" run --preset preview --set specimen.fibre_orientation_deg=45 \
  --set probes.target_standard_error=0.5 --out "$WORK/run"
grep -q "^status: completed" "$WORK/out.txt" || fail "not completed: $(cat "$WORK/out.txt")"
grep -q "^stopped: steady force resolved to [0-9.]* % at 0\.[0-9]* mm of cut (target 50 % of the mean, F_c and F_t)$" \
  "$WORK/out.txt" || fail "no stop reason on the terminal: $(cat "$WORK/out.txt")"
[ -e "$WORK/run/run.h5" ] && [ ! -e "$WORK/run/checkpoint.h5" ] || fail "a stopped run leaves run.h5 and no checkpoint"

printf 'preset = "preview"\n[[axis]]\nkey = "probes.target_standard_error"\nvalues = [0, 0.5]\n' > "$WORK/study.toml"
expect_exit 2 "study --set over the swept target" -- "$CHIPDEM" study "$WORK/study.toml" \
  --set probes.target_standard_error=0.1 --out "$WORK/s"
expect_stderr "swept by the axis" "study --set over the swept target"
printf 'preset = "preview"\n[[axis]]\nkey = "specimen.fibre_orientation_deg"\nvalues = [0, 45]\n' > "$WORK/sweep.toml"
expect_exit 2 "study --set of a bad target" -- "$CHIPDEM" study "$WORK/sweep.toml" \
  --set probes.target_standard_error=-1 --out "$WORK/s"
expect_stderr "probes.target_standard_error = -1" "study --set of a bad target"
[ ! -e "$WORK/s" ] || fail "a refused study left an output folder"
finish
