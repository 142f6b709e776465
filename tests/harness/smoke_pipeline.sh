#!/usr/bin/env bash
# Smoke-size pipeline (bench_methods --profile smoke): checks that shards partition the points,
# that the merge refuses an incomplete split, that a restart skips complete shards, and that every
# expected table, column and plot is produced (scripts/check_outputs.py). No timing thresholds.
set -euo pipefail
build=$1; src=$2
py=/usr/bin/python3
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
fail() { echo "smoke_pipeline: FAIL: $*" >&2; exit 1; }

# Shards partition the points.
all=$("$build/bin/bench_methods" --profile smoke --list | sort)
parts=$(for i in 0 1 2; do "$build/bin/bench_methods" --profile smoke --shard $i/3 --list; done | sort)
[ -n "$all" ] || fail "no points listed"
[ "$all" = "$parts" ] || fail "shards 0/3..2/3 do not partition the points"
"$build/bin/bench_methods" --profile smoke --shard 3/3 --list >/dev/null 2>&1 && fail "--shard 3/3 accepted"

# One shard alone does not merge.
$py "$src/scripts/pipeline.py" --profile smoke --build "$build" --results "$out" --shard 0/2
[ -f "$out/raw/smoke/shard-0-of-2.json" ] || fail "shard 0/2 not written"
if $py "$src/scripts/make_tables.py" --profile smoke --build "$build" --results "$out" 2>/dev/null; then
  fail "merge accepted an incomplete split"
fi
# The rest of the split (shard 0 is skipped as complete), then merge, tables and plots.
before=$(stat -c %Y "$out/raw/smoke/shard-0-of-2.json")
$py "$src/scripts/pipeline.py" --profile smoke --build "$build" --results "$out" --shards 2
[ "$(stat -c %Y "$out/raw/smoke/shard-0-of-2.json")" = "$before" ] || fail "complete shard 0 was rerun"
$py "$src/scripts/check_outputs.py" --results "$out" --build "$build" --profile smoke || fail "outputs incomplete"

# The check itself can fail: drop a column and a plot.
sed -i '1s/,paper_ms$//' "$out/tables/table2_teapot.csv"
rm "$out/plots/render_config6.png"
if $py "$src/scripts/check_outputs.py" --results "$out" 2>/dev/null; then fail "check_outputs missed damage"; fi
echo "smoke_pipeline: ok" >&2
