# Bad scenes and options: exit 2 and a message naming file, line, key and value.
source "$(dirname "$0")/common.sh"
printf '[tool]\nrake_angel_deg = 10\n' > "$WORK/typo.toml"
expect_exit 2 "unknown key" -- "$CHIPDEM" run "$WORK/typo.toml" --out "$WORK/o1"
expect_stderr "typo.toml:2" "unknown key location"
expect_stderr "rake_angle_deg" "unknown key suggestion"
[ ! -e "$WORK/o1/run.h5" ] || fail "a refused scene left a run.h5"

printf '[cut]\ndepth_of_cut_mm = -1\n' > "$WORK/range.toml"
expect_exit 2 "out of range" -- "$CHIPDEM" run "$WORK/range.toml" --out "$WORK/o2"
expect_stderr "depth_of_cut_mm" "range key"
expect_stderr "range.toml:2" "range location"

expect_exit 2 "bad --set" -- "$CHIPDEM" run --set tool.rake_angle_deg=abc --out "$WORK/o3"
expect_stderr "--set" "bad --set names its origin"

expect_exit 2 "inconsistent angles" -- "$CHIPDEM" run --set tool.rake_angle_deg=60 --set tool.clearance_angle_deg=40 --out "$WORK/o4"
expect_stderr "clearance" "inconsistency names the keys"

expect_exit 2 "missing --out" -- "$CHIPDEM" run
expect_exit 2 "missing scene file" -- "$CHIPDEM" run "$WORK/none.toml" --out "$WORK/o5"

touch "$WORK/readonly" && chmod 0444 "$WORK/readonly"
expect_exit 4 "output path is a file" -- "$CHIPDEM" run --preset preview --out "$WORK/readonly"
expect_exit 4 "output folder below a file" -- "$CHIPDEM" run --preset preview --out "$WORK/readonly/sub"
expect_stderr "cannot create output folder" "output folder below a file: message"
if [ "$(id -u)" -ne 0 ]; then  # root writes into read-only folders anyway
  mkdir -p "$WORK/ro" && chmod 0555 "$WORK/ro"
  expect_exit 4 "read-only output folder" -- "$CHIPDEM" run --preset preview --out "$WORK/ro"
  expect_stderr "not writable" "read-only output folder: message"
  chmod 0755 "$WORK/ro"
fi
finish
