#!/usr/bin/env bash
# Smoke-size motion benchmark (bench_motion --profile smoke) through scripts/make_motion_tables.py:
# every table file, its provenance sidecar and the plot are produced, the columns are the documented
# ones, and no certified row misses a ground-truth collision. Bad arguments exit 2. No timing thresholds.
set -euo pipefail
build=$1; src=$2
py=/usr/bin/python3
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
fail() { echo "smoke_motion: FAIL: $*" >&2; exit 1; }
$py "$src/scripts/make_motion_tables.py" --build "$build" --profile smoke --results "$out"
for ext in csv md tex meta.json; do [ -s "$out/tables/motion_checks.$ext" ] || fail "motion_checks.$ext missing"; done
for ext in png svg; do [ -s "$out/plots/motion_missed_vs_time.$ext" ] || fail "plot .$ext missing"; done
$py - "$out/tables/motion_checks.csv" "$out/tables/motion_checks.meta.json" <<'PY' || fail "table content"
import csv, json, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert rows, "no rows"
need = ["scene", "set", "caps", "method", "motions", "truth collide", "missed", "false alarms", "median us",
        "median queries"]
for c in need:
    assert c in rows[0], "column %s missing" % c
cert = [r for r in rows if r["method"] == "certified"]
assert cert, "no certified rows"
assert all(r["missed"] == "0" for r in cert), "certified missed a collision"
meta = json.load(open(sys.argv[2]))
assert "git_revision" in meta and "reference" in meta, "provenance incomplete"
PY
status=0
"$build/bin/bench_motion" --profile nope --out "$out/x.json" 2>/dev/null || status=$?
[ "$status" = 2 ] || fail "unknown profile gave status $status, not 2"
echo "smoke_motion: ok"
