# bench/time-to-answer's tables from a kept sample of its outputs (--from): the figures it reads
# out of summary.csv, the run and render logs and its own timings, its rows when outputs are
# missing, and its bad options. The sample is a real --quick run on this machine, its logs cut to
# the lines the script reads and its printed scenes to the frame interval.
# $1: the source tree, $2: a scratch folder.
SOURCE=$1
source "$SOURCE/tests/cli/common.sh" "" "$2"
report() { python3 "$SOURCE/bench/time-to-answer" --from "$@" > "$WORK/table.md" 2> "$WORK/err.txt"; }

sample="$SOURCE/tests/bench/time-to-answer-sample"
report "$sample" || fail "the sample's tables: exit $?"
table_has "measured 2026-12-24 06:14 UTC, --quick" "the date of the measurement"
table_has "| the validation set | 6 (5 completed) | 56.8 s | 12.3 s | 9.23e+07 | - (no target) |" "the validation row"
table_has "| orientation sweep to a resolved force | 12 (12 completed) | 189 s (3.2 min) | 41.4 s | 3.9e+08 | 6 of 12 (cut 0.167-0.2 mm) |" "the sweep row"
table_has '`build/app/chipdem study share/studies/orientation-sweep.toml --set preset=preview' "the sweep's command"
table_has "| \`preview\` | 202 | 1 us (13 frames, 0.1 mm of cut) | 0.504 s / 0.124 s | 0.578 s / 0.180 s | **1.15** / 1.45 |" "the preview render row"
table_has "| \`fine\` | 2221 | 0.25 us (9 frames, 0.01 mm of cut) | 4.947 s / 1.105 s | 0.909 s / 0.252 s | **0.18** / 0.23 |" "the fine render row"
rows=$(grep -c '^| ' "$WORK/table.md")
[ "$rows" -eq 7 ] || fail "the sample's tables have $rows rows, expected 7 (2 headers, 2 questions, 3 presets)"

# One part asked for: only its table.
report "$sample" --only render || fail "--only render: exit $?"
grep -q "validation set" "$WORK/table.md" && fail "--only render shows the validation row"
table_has "| \`default\` | 606 |" "--only render keeps the render rows"

# Outputs missing: the rows stay, saying so.
partial="$WORK/partial"
cp -r "$sample" "$partial"
rm -r "$partial/sweep" "$partial/render-fine/render.log.time.json"
report "$partial" || fail "the tables without some outputs: exit $?"
table_has "| orientation sweep to a resolved force | ? | not run |" "the sweep without its output"
table_has "| \`fine\` | ? | ? | not run |" "fine without its render"
table_has "| \`preview\` | 202 |" "the rows whose outputs are there"

# Bad options: exit 2, saying what is valid.
python3 "$SOURCE/bench/time-to-answer" --only validate,plots --from "$sample" > /dev/null 2> "$WORK/err.txt"
[ $? -eq 2 ] || fail "--only with an unknown part: not exit 2"
expect_stderr "unknown part 'plots' (valid: validate, sweep, render)" "--only with an unknown part"
python3 "$SOURCE/bench/time-to-answer" --from "$WORK" > /dev/null 2> "$WORK/err.txt"
[ $? -eq 2 ] || fail "--from a folder without settings.txt: not exit 2"
expect_stderr "no settings.txt there" "--from a folder without settings.txt"
finish
