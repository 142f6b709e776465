#!/usr/bin/env bash
# The planning benchmark at smoke size (scripts/run_planning.py --profile smoke): every output is
# produced (OMPL logs, Planner Arena's SQLite with its tables, run tables, the summary table with its
# provenance, the plot), every exact@certified path is certified correct, a rerun resumes without
# running anything, and a bad argument to bench_planning exits 2. No timing thresholds.
set -euo pipefail
build=$1; src=$2
py=/usr/bin/python3
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
fail() { echo "smoke_planning: FAIL: $*" >&2; exit 1; }
$py "$src/scripts/run_planning.py" --build "$build" --profile smoke --results "$out"
raw="$out/raw/smoke/planning"
ls "$raw"/logs/*.log >/dev/null || fail "no OMPL logs"
for ext in csv md tex meta.json; do [ -s "$out/tables/planning_summary.$ext" ] || fail "planning_summary.$ext missing"; done
for ext in png svg; do for p in planning_success_vs_time planning_time_breakdown; do [ -s "$out/plots/$p.$ext" ] || fail "plot $p.$ext missing"; done; done
$py - "$raw/planning.db" "$out/tables/planning_summary.csv" "$out/tables/planning_summary.meta.json" "$raw/runs" <<'PY' || fail "content"
import csv, glob, json, sqlite3, sys
db = sqlite3.connect(sys.argv[1])
tables = {r[0] for r in db.execute("select name from sqlite_master where type='table'")}
for t in ("experiments", "plannerConfigs", "runs"):
    assert t in tables, "table %s missing from the database" % t
assert db.execute("select count(*) from runs").fetchone()[0] > 0, "no runs in the database"
rows = list(csv.DictReader(open(sys.argv[2])))
assert rows, "no summary rows"
for c in ("scene", "planner", "method", "motion", "self collision", "solved %", "correct %", "wrong paths",
          "time median s", "collision checks median", "checking share %"):
    assert c in rows[0], "column %s missing" % c
assert all(r["self collision"] == "on" for r in rows)
runs = [r for f in glob.glob(sys.argv[4] + "/*.csv") for r in csv.DictReader(open(f))]
exact = [r for r in runs if r["motion"] == "certified" and r["exact_solution"] == "1"]
assert all(r["certified_correct"] == "1" for r in exact), "an exact@certified path is not certified correct"
assert all(int(r["collision_checks"]) > 0 for r in runs), "a run without collision checks"
meta = json.load(open(sys.argv[3]))
assert "git_revision" in meta and "definitions" in meta, "provenance incomplete"
PY
# The logged planner settings are those after setup (which fills in RRTConnect's range from the space).
grep -A3 "geometric_RRTConnect" "$raw"/logs/*.log | grep -m1 "^.*range = " | grep -vq "range = 0$" \
  || fail "the log records RRTConnect's range before setup (0)"
# Resume: nothing runs again (the task files are kept, not rewritten).
before=$(stat -c %Y "$raw"/runs/*.csv | sort | tr '\n' ' ')
$py "$src/scripts/run_planning.py" --build "$build" --profile smoke --results "$out" 2>"$out/resume.err"
after=$(stat -c %Y "$raw"/runs/*.csv | sort | tr '\n' ' ')
[ "$before" = "$after" ] || fail "a resumed run rewrote finished tasks"
grep -q "tasks (" "$out/resume.err" && fail "a resumed run ran a task again"
status=0
"$build/bin/bench_planning" --scene "$src/datasets/scenes/thin.json" --problems x --row 1 --method exact \
  --motion certified --planners RRT --time 1 --runs 1 --seed 1 --out-log "$out/x.log" --out-runs "$out/x.csv" 2>/dev/null || status=$?
[ "$status" = 2 ] || fail "an unknown planner gave status $status, not 2"
# A goal the conservative octree rejects (free by the exact reference) is a result: exit 0, every
# run unsolved with OMPL's status, and a log that ompl_benchmark_statistics reads.
"$build/bin/bench_planning" --scene "$src/datasets/scenes/shelf.json" --problems "$src/datasets/problems/shelf.reach-low" \
  --row 2 --method fcl-octree:10:16 --motion ompl-discrete:0.01 --planners RRTConnect,PRM --time 1 --runs 2 --seed 1 \
  --self-collision --out-log "$out/rejected.log" --out-runs "$out/rejected.csv" 2>"$out/rejected.err" \
  || fail "a goal rejected by the method under test: status $?"
grep -q "rejects the goal" "$out/rejected.err" || fail "the rejection is not reported"
ompl_benchmark_statistics -d "$out/rejected.db" "$out/rejected.log" >/dev/null || fail "OMPL cannot read the log"
$py - "$out/rejected.csv" "$out/rejected.db" <<'PY' || fail "rejected runs"
import csv, sqlite3, sys
runs = list(csv.DictReader(open(sys.argv[1])))
assert len(runs) == 4, "%d runs, not 2 planners x 2" % len(runs)
for r in runs:
    assert r["status"] == "Invalid goal" and r["exact_solution"] == "0" and r["certified_correct"] == "0", r
    assert float(r["time"]) == 0 and int(r["collision_checks"]) == 0, r
db = sqlite3.connect(sys.argv[2])
assert db.execute("select count(*) from runs where status = 2").fetchone()[0] == 4, "4 INVALID_GOAL runs in the db"
PY
echo "smoke_planning: ok"
