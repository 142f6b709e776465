#!/usr/bin/env bash
# datasets/problems/ is what scripts/make-planning-problems makes with this build (seeded: the same
# files, byte for byte), and the generator's bad input exits 2 with one line.
set -euo pipefail
build=$1; src=$2
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
fail() { echo "problems_reproduce: FAIL: $*" >&2; exit 1; }
"$src/scripts/make-planning-problems" "$build" "$out" 2>/dev/null
for f in "$src"/datasets/problems/*.csv; do
  cmp -s "$f" "$out/$(basename "$f")" || fail "$(basename "$f") differs from a regeneration"
done
[ "$(ls "$out" | wc -l)" = "$(ls "$src"/datasets/problems/*.csv | wc -l)" ] || fail "file count differs"
status=0
"$build/bin/make_planning_problems" --scene "$src/datasets/scenes/thin.json" --count 2 --start-tip 1,2,3 \
  --out-start "$out/a" --out-goal "$out/b" 2>"$out/err" || status=$?
[ "$status" = 2 ] || fail "a bad box gave status $status, not 2"
grep -q -- "--start-tip: must be x0,y0,z0,x1,y1,z1" "$out/err" || fail "message: $(cat "$out/err")"
[ "$(wc -l < "$out/err")" = 1 ] || fail "more than one line"
status=0
"$build/bin/make_planning_problems" --scene "$src/datasets/scenes/thin.json" --count 2 --max-samples 100 \
  --start-tip 5,5,5,6,6,6 --out-start "$out/a" --out-goal "$out/b" 2>"$out/err" || status=$?
[ "$status" = 2 ] || fail "an impossible box gave status $status, not 2"
grep -q "found 0 starts" "$out/err" || fail "message: $(cat "$out/err")"
echo "problems_reproduce: ok"
