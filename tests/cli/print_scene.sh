# --print-scene prints a complete scene that loads back to the same scene; --list-models lists laws.
source "$(dirname "$0")/common.sh"
expect_exit 0 "print scene" -- "$CHIPDEM" run --print-scene --set tool.rake_angle_deg=-7.5
cp "$WORK/out.txt" "$WORK/printed.toml"
grep -q "rake_angle_deg = -7.5" "$WORK/printed.toml" || fail "override not in the printed scene"
expect_exit 0 "reload printed scene" -- "$CHIPDEM" run "$WORK/printed.toml" --print-scene
cmp -s "$WORK/printed.toml" "$WORK/out.txt" || fail "printed scene does not round-trip"
expect_exit 0 "list models" -- "$CHIPDEM" run --list-models
for law in beam linear-dashpot hertz incremental-coulomb; do
  grep -q "$law" "$WORK/out.txt" || fail "--list-models lacks $law"
done
finish
