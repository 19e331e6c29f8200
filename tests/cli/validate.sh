# `chipdem validate`: the built-in set's cases, bad input (exit 2, nothing run or written), and a
# small set run for real: the exit code is the report's verdict (0 all criteria hold, 1 not).
source "$(dirname "$0")/common.sh"
expect_exit 0 "list the validation cases" -- "$CHIPDEM" validate --list-cases
[ "$(tr '\n' ' ' < "$WORK/out.txt")" = "theta000_default theta045_default theta090_default theta135_default theta045_fine theta090_fine " ] \
  || fail "validation cases: $(cat "$WORK/out.txt")"
expect_exit 2 "unknown preset" -- "$CHIPDEM" validate --preset coarse --out "$WORK/o"
expect_stderr '--preset: preset = "coarse" is not a known name' "unknown preset"
expect_exit 2 "equal presets" -- "$CHIPDEM" validate --preset fine --out "$WORK/o"
expect_stderr 'both "fine"' "equal presets"
expect_exit 2 "--set over a swept key" -- "$CHIPDEM" validate --set specimen.fibre_orientation_deg=30 --out "$WORK/o"
expect_stderr "swept by the axis" "--set over a swept key"
expect_exit 2 "no --out" -- "$CHIPDEM" validate
expect_stderr "--out DIR is required" "no --out"
printf 'specimen.fibre_orientation_deg,F_c_N_per_mm\n45,30\n' > "$WORK/measured.csv"
expect_exit 2 "measured file without F_t" -- "$CHIPDEM" validate --measured "$WORK/measured.csv" --out "$WORK/o"
expect_stderr "measured.csv:1: no column 'F_t_N_per_mm'" "measured file without F_t"
[ ! -e "$WORK/o" ] || fail "an output folder was made for bad input"

# Two short cases: 0 deg on the preview preset, and on the default one for the convergence check.
printf '[overrides]\n"cut.depth_of_cut_mm" = 0.1\n[[axis]]\nkey = "specimen.fibre_orientation_deg"\nvalues = [0]\n[[axis]]\nkey = "preset"\nvalues = ["default"]\n[[also]]\npreset = "fine"\n' > "$WORK/set.toml"
"$CHIPDEM" validate --validation-set "$WORK/set.toml" --preset preview --reference-preset default \
  --set cut.cut_length_mm=0.03 --jobs 2 --out "$WORK/v" > "$WORK/out.txt" 2> "$WORK/err.txt"
code=$?
if grep -q '^  "pass": true,$' "$WORK/v/report.json"; then want=0; else want=1; fi
[ "$code" -eq "$want" ] || fail "exit $code, but report.json says $want; stderr: $(cat "$WORK/err.txt")"
for id in theta000_preview theta000_default; do
  grep -q "\"case_id\": \"$id\", \"parameters\"" "$WORK/v/report.json" || fail "report.json lacks case $id"
  grep -q "| $id | preview\|| $id | default" "$WORK/v/report.md" || fail "report.md lacks case $id"
done
for name in contact resolved converged magnitude stable; do
  grep -q "{\"name\": \"$name\"" "$WORK/v/report.json" || fail "report.json lacks criterion $name"
  grep -q "^$name: " "$WORK/out.txt" || fail "no result line for $name"
done
grep -q '"magnitude", "description": "[^"]*", "pass": false' "$WORK/v/report.json" \
  || fail "magnitude should fail: the set has no 90 deg case"
finish
