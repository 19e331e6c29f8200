# Helpers for the CLI tests: $1 of the test is the chipdem binary, $2 a scratch folder.
set -u
CHIPDEM=$1
WORK=$2
rm -rf "$WORK" && mkdir -p "$WORK"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
# expect_exit CODE DESCRIPTION -- command...
expect_exit() {
  local want=$1 what=$2; shift 3
  "$@" > "$WORK/out.txt" 2> "$WORK/err.txt"
  local got=$?
  [ "$got" -eq "$want" ] || fail "$what: exit $got, expected $want; stderr: $(cat "$WORK/err.txt")"
}
expect_stderr() {  # PATTERN DESCRIPTION
  grep -q -- "$1" "$WORK/err.txt" || fail "$2: stderr lacks '$1': $(cat "$WORK/err.txt")"
}
finish() {
  if [ "$failures" -eq 0 ]; then echo "all checks passed"; exit 0; fi
  echo "$failures check(s) failed"; exit 1
}
