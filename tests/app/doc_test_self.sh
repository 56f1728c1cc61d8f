#!/usr/bin/env bash
# The doc test itself (issue 19): it fails on a stale quoted figure and on an unmarked command
# block, passes a page whose examples hold, and --update rewrites only what is stale.
# Usage: doc_test_self.sh PILSIM
set -u
pilsim=$1
here=$(cd "$(dirname "$0")/../.." && pwd)
data=$here/tests/data/doc_test
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
# (PILSIM_UPDATE_DOCS from a `PILSIM_UPDATE_DOCS=1 ctest -L docs` must not rewrite the data)
dt() { env -u PILSIM_UPDATE_DOCS python3 "$here/tools/doc_test.py" --pilsim "$pilsim" "$@"; }

dt "$data/good.md" > "$tmp/out" 2>&1 || fail "good.md: $(cat "$tmp/out")"
dt "$data/stale.md" > "$tmp/out" 2>&1 && fail "a stale figure passed"
grep -q "printed something else" "$tmp/out" || fail "stale: $(cat "$tmp/out")"
grep -q "^      table_assembly: method pil2, d = 1.00, seed 2" "$tmp/out" || fail "stale: the program's output not shown"
dt "$data/unmarked.md" > "$tmp/out" 2>&1 && fail "an unmarked command block passed"
grep -q "a command block without a doc-test marker" "$tmp/out" || fail "unmarked: $(cat "$tmp/out")"
# --update rewrites the stale block with what the program prints, and then it passes
cp "$data/stale.md" "$data/good.md" "$tmp/"
dt --update "$tmp/stale.md" "$tmp/good.md" > "$tmp/out" 2>&1 || fail "update: $(cat "$tmp/out")"
cmp -s "$data/good.md" "$tmp/good.md" || fail "--update changed a page that holds"
grep -q "^table_assembly: method pil2, d = 1.00, seed 2" "$tmp/stale.md" || fail "not rewritten: $(cat "$tmp/stale.md")"
dt "$tmp/stale.md" > "$tmp/out" 2>&1 || fail "rewritten page fails: $(cat "$tmp/out")"
echo ok
