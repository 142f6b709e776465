#!/usr/bin/env bash
# The smoke profile through scripts/slurm/submit on a one-node cluster of this machine.
#   slurm_smoke.sh match BUILD SRC   the merged tables (benchmarks, the exactness summary, the
#                                    planning summary and the motion validation) equal those of the
#                                    local smoke runs, timing columns (and what times decide) aside
#   slurm_smoke.sh rerun BUILD SRC   one benchmark and one planning task killed: the merge refuses
#                                    and names them, the rerun command it prints completes the run;
#                                    requeued complete tasks skip their outputs
# Exit 77 (CTest skip) with "SKIP: reason" when no cluster can start here. No timing thresholds.
set -euo pipefail
mode=$1; build=$2; src=$3
py=/usr/bin/python3
tmp=$(mktemp -d)
chmod 0755 "$tmp"   # munged needs world-execute on every folder above its socket
cleanup() {
  "$src/scripts/slurm/cluster" stop "$tmp/cluster" >/dev/null 2>&1 || true
  rm -rf "$tmp"
}
trap cleanup EXIT
fail() {
  for f in "$tmp"/slurm-results/slurm/smoke/logs/*.out; do [ -f "$f" ] && { echo "--- $f" >&2; tail -n 15 "$f" >&2; }; done
  echo "slurm_smoke: FAIL: $*" >&2; exit 1
}
export PATH=$PATH:/usr/sbin

if ! conf=$("$src/scripts/slurm/cluster" start "$tmp/cluster" 2>"$tmp/cluster-start.err"); then
  echo "SKIP: no one-node Slurm cluster here: $(grep -m1 'cannot start' "$tmp/cluster-start.err" || tail -n 1 "$tmp/cluster-start.err")"
  exit 77
fi
export "$conf"   # SLURM_CONF=...

# Polls one job until it ends (sbatch --wait polls at 2, 10, 42 s: too slow for short jobs).
wait_job() {
  local id=$1 state i
  for i in $(seq 1 600); do
    state=$(timeout 10 scontrol -o show job "$id" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | head -n 1 | cut -d= -f2 || true)
    case "$state" in COMPLETED|FAILED|CANCELLED|TIMEOUT|NODE_FAIL|OUT_OF_MEMORY|PREEMPTED) echo "$state"; return 0 ;; esac
    sleep 1
  done
  echo "NEVER_ENDED"
}
job() { $py -c "import json,sys; print(json.load(open(sys.argv[1]))['jobs'].get(sys.argv[2], ''))" \
          "$out/slurm/smoke/jobs.json" "$1"; }
out=$tmp/slurm-results

if [ "$mode" = match ]; then
  "$src/scripts/slurm/submit" --profile smoke --build "$build" --results "$out" --no-report >/dev/null
  state=$(wait_job "$(job merge)")
  [ "$state" = COMPLETED ] || fail "merge job ended $state"
  $py "$src/scripts/check_outputs.py" --results "$out" --build "$build" --profile smoke || fail "outputs incomplete"
  [ -s "$out/slurm/smoke/run.meta.json" ] || fail "no run.meta.json (per-array wall and CPU times)"

  # The same smoke run locally: the pipeline, and each validation run as scripts/run-validation runs it.
  local=$tmp/local-results
  $py "$src/scripts/pipeline.py" --profile smoke --build "$build" --results "$local" --skip-renders >/dev/null 2>&1 \
    || fail "local smoke pipeline failed"
  "$src/scripts/run-validation" --profile smoke --list | while read -r scene set caps methods; do
    "$build/bin/cdecom" validate --scene "$scene" --set "$set" --caps "$caps" --methods "$methods" \
      --out-dir "$local/validation" >/dev/null 2>&1 || exit 1
  done || fail "local validation failed"
  $py "$src/scripts/make_exactness_summary.py" "$build" --results "$local" 2>/dev/null || fail "local summary failed"
  $py "$src/scripts/run_planning.py" --profile smoke --build "$build" --results "$local" >/dev/null 2>&1 \
    || fail "local planning failed"
  $py "$src/scripts/run_motion_validation.py" --profile smoke --build "$build" --results "$local" >/dev/null 2>&1 \
    || fail "local motion validation failed"
  for t in planning_summary motion_validation; do
    [ -s "$out/tables/$t.csv" ] || fail "the Slurm run wrote no $t table"
  done
  # Every path exact@certified returned was certified free (the planning rows' times aside).
  $py - "$out/tables/planning_summary.csv" <<'PY' || fail "exact@certified returned a wrong path through Slurm"
import csv, sys
rows = [r for r in csv.DictReader(open(sys.argv[1])) if (r["method"], r["motion"]) == ("exact", "certified")]
sys.exit(0 if rows and all(r["wrong paths"] == "0" for r in rows) else 1)
PY
  $py "$src/scripts/slurm/compare_tables.py" "$local" "$out" || fail "Slurm tables differ from the local run"
  # The comparison can fail: change one verdict count in a copy.
  cp -r "$out/tables" "$tmp/damaged"; mkdir -p "$tmp/d"; mv "$tmp/damaged" "$tmp/d/tables"
  $py - "$tmp/d/tables/exactness_summary.csv" <<'PY'
import csv, sys
rows = list(csv.reader(open(sys.argv[1])))
k = rows[0].index("false_negative")
rows[1][k] = str(int(rows[1][k]) + 1)
csv.writer(open(sys.argv[1], "w", newline=""), lineterminator="\n").writerows(rows)
PY
  if $py "$src/scripts/slurm/compare_tables.py" "$local" "$tmp/d" >/dev/null 2>&1; then fail "comparison missed a changed count"; fi
  echo "slurm_smoke: match ok" >&2
  exit 0
fi

[ "$mode" = rerun ] || { echo "usage: slurm_smoke.sh match|rerun BUILD SRC" >&2; exit 2; }
# Held, so that the task is killed before it can finish, whatever the machine's speed.
"$src/scripts/slurm/submit" --profile smoke --build "$build" --results "$out" --no-report --hold >/dev/null
bench=$(job bench); val=$(job validation); planning=$(job planning); motion=$(job motion); merge=$(job merge)
scancel "${bench}_1" "${planning}_1"
scontrol release "$bench,$val,$planning,$motion"
state=$(wait_job "$merge")
[ "$state" = FAILED ] || fail "merge job ended $state with a killed task (expected FAILED: it must refuse)"
log=$(ls "$out"/slurm/smoke/logs/merge-"$merge".out)
grep -q "benchmark task 1 (shard 1/2) did not complete" "$log" || fail "merge did not name task 1"
grep -q "planning task 1 (" "$log" || fail "merge did not name planning task 1"
grep -q "validation task [0-9]* (\|planning task 0 (\|motion task [0-9]* (" "$log" && fail "merge named a task that completed"
rerun=$(sed -n 's/^RERUN: //p' "$log")
[ -n "$rerun" ] || fail "merge printed no rerun command"
case "$rerun" in
  *"--bench-tasks 1 --validation-tasks none --planning-tasks 1 --motion-tasks none"*) ;;
  *) fail "rerun command is not for the killed tasks only: $rerun" ;;
esac
p0=$out/raw/smoke/planning/runs/$($py "$src/scripts/run_planning.py" --profile smoke --list | head -n 1).json
p1=$out/raw/smoke/planning/runs/$($py "$src/scripts/run_planning.py" --profile smoke --list | sed -n 2p).json
[ -f "$p0" ] || fail "planning task 0 left no sidecar"
[ -f "$p1" ] && fail "the killed planning task 1 left a sidecar"
pbefore=$(stat -c %y "$p0")
[ -f "$out/raw/smoke/shard-0-of-2.json" ] || fail "shard 0 missing"
[ -f "$out/raw/smoke/shard-1-of-2.json" ] && fail "the killed shard 1 left a shard file"
before=$(stat -c %y "$out/raw/smoke/shard-0-of-2.json")
eval "$rerun" >/dev/null
[ "$(job validation)$(job motion)" = "" ] || fail "the rerun submitted validation or motion tasks"
state=$(wait_job "$(job merge)")
[ "$state" = COMPLETED ] || fail "merge after the rerun ended $state"
[ "$(stat -c %y "$out/raw/smoke/shard-0-of-2.json")" = "$before" ] || fail "complete shard 0 was rerun"
[ "$(stat -c %y "$p0")" = "$pbefore" ] || fail "complete planning task 0 was rerun"
[ -f "$p1" ] || fail "the rerun did not complete planning task 1"
$py "$src/scripts/check_outputs.py" --results "$out" --build "$build" --profile smoke || fail "outputs incomplete after the rerun"

# A requeued task (--array with a subset) whose output is complete skips it, as locally.
vmeta=$(ls "$out"/validation/*-summary.meta.json | head -n 1)
vbefore=$(stat -c %y "$vmeta")
mmeta=$out/raw/validation/motion-smoke/plate-flat.meta.json
[ -f "$mmeta" ] || fail "motion task 0 left no sidecar"
mbefore=$(stat -c %y "$mmeta")
"$src/scripts/slurm/submit" --profile smoke --build "$build" --results "$out" --no-report \
  --bench-tasks 0 --validation-tasks 0 --planning-tasks 0 --motion-tasks 0 >/dev/null
state=$(wait_job "$(job merge)")
[ "$state" = COMPLETED ] || fail "merge after requeuing complete tasks ended $state"
[ "$(stat -c %y "$out/raw/smoke/shard-0-of-2.json")" = "$before" ] || fail "requeued complete shard 0 was rerun"
[ "$(stat -c %y "$vmeta")" = "$vbefore" ] || fail "requeued complete validation run was rerun"
[ "$(stat -c %y "$p0")" = "$pbefore" ] || fail "requeued complete planning task 0 was rerun"
[ "$(stat -c %y "$mmeta")" = "$mbefore" ] || fail "requeued complete motion unit was rerun"

# Task 0's files with fewer methods (as --profile exactness writes them) do not complete it: rerun.
read -r vscene vset vcaps vmethods < <("$src/scripts/run-validation" --profile smoke --list | head -n 1)
vmeta0="$out/validation/validation-$vscene-${vset/:/}-$vcaps-summary.meta.json"
[ -f "$vmeta0" ] || fail "no sidecar $vmeta0 for validation task 0"
$py - "$vmeta0" <<'PY'
import json, sys
meta = json.load(open(sys.argv[1]))
meta["methods"] = meta["methods"][:2]
json.dump(meta, open(sys.argv[1], "w"))
PY
"$src/scripts/slurm/submit" --profile smoke --build "$build" --results "$out" --no-report \
  --bench-tasks none --validation-tasks 0 --planning-tasks none --motion-tasks none >/dev/null
state=$(wait_job "$(job merge)")
[ "$state" = COMPLETED ] || fail "merge after rerunning a validation with missing methods ended $state"
$py - "$vmeta0" "$vmethods" <<'PY' || fail "validation task 0 with missing methods was skipped, not rerun"
import json, sys
names = [m["name"] for m in json.load(open(sys.argv[1]))["methods"]]
sys.exit(0 if names == sys.argv[2].split(",") else 1)
PY
# One array alone (--no-bench etc.): merged, and the earlier merge's record of the others is kept.
"$src/scripts/slurm/submit" --profile smoke --build "$build" --results "$out" --no-report \
  --no-bench --no-validation --no-motion >/dev/null
state=$(wait_job "$(job merge)")
[ "$state" = COMPLETED ] || fail "merge of the planning array alone ended $state"
$py - "$out/slurm/smoke/run.meta.json" <<'PY' || fail "run.meta.json lost the earlier arrays' times"
import json, sys
arrays = json.load(open(sys.argv[1]))["arrays"]
sys.exit(0 if all(arrays.get(k) and arrays[k]["tasks"] > 0 for k in ("bench", "validation", "planning", "motion")) else 1)
PY
echo "slurm_smoke: rerun ok" >&2
