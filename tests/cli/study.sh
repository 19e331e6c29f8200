# `chipdem study`: --list-cases, bad study files (exit 2 with file:line), an unknown --case,
# --collect on an empty folder (exit 3, cases missing).
source "$(dirname "$0")/common.sh"
SRC=$(cd "$(dirname "$0")/../.." && pwd)
expect_exit 0 "list the smoke cases" -- "$CHIPDEM" study "$SRC/share/studies/smoke.toml" --list-cases
[ "$(tr '\n' ' ' < "$WORK/out.txt")" = "theta000 theta045 theta090 " ] || fail "smoke cases: $(cat "$WORK/out.txt")"
expect_exit 0 "list the orientation sweep" -- "$CHIPDEM" study "$SRC/share/studies/orientation-sweep.toml" --list-cases
[ "$(wc -l < "$WORK/out.txt")" -eq 12 ] || fail "orientation sweep has $(wc -l < "$WORK/out.txt") cases, expected 12"
printf '[[axis]]\nkey = "tool.rake_angle_deg"\nvalues = [0, 75]\n' > "$WORK/bad.toml"
expect_exit 2 "value out of range" -- "$CHIPDEM" study "$WORK/bad.toml" --out "$WORK/o"
expect_stderr "bad.toml:3:14: tool.rake_angle_deg = 75 is out of range" "out-of-range axis value"
[ ! -e "$WORK/o" ] || fail "an output folder was made for a bad study"
expect_exit 2 "unknown case" -- "$CHIPDEM" study "$SRC/share/studies/smoke.toml" --out "$WORK/o" --case nope
expect_stderr "no such case" "unknown case"
expect_exit 3 "collect with nothing on disk" -- "$CHIPDEM" study "$SRC/share/studies/smoke.toml" --out "$WORK/c" --collect
expect_stderr "theta045: missing" "missing cases listed"
expect_exit 2 "no --out" -- "$CHIPDEM" study "$SRC/share/studies/smoke.toml"
finish
