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
# A report's table: PATTERN DESCRIPTION, a fixed string $WORK/table.md must hold (its stderr in
# $WORK/err.txt is shown with it on failure).
table_has() {
  grep -qF -- "$1" "$WORK/table.md" || fail "$2: the table lacks '$1':"$'\n'"$(cat "$WORK/table.md" "$WORK/err.txt")"
}
finish() {
  if [ "$failures" -eq 0 ]; then echo "all checks passed"; exit 0; fi
  echo "$failures check(s) failed"; exit 1
}
# expect_doc_shows FILE DOC: one of DOC's ```bash blocks is FILE's text, line for line
expect_doc_shows() {
  local file=$1 doc=$2 k
  rm -rf "$WORK/doc_blocks" && mkdir -p "$WORK/doc_blocks"
  awk -v dir="$WORK/doc_blocks" '/^```bash$/ { n++; on = 1; next } /^```$/ { on = 0; next }
                                  on { print > (dir "/" n) }' "$doc"
  for k in "$WORK"/doc_blocks/*; do cmp -s "$k" "$file" && return 0; done
  fail "$doc does not show $file as it is (a \`\`\`bash block with its text)"
}
