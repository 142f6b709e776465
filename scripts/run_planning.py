#!/usr/bin/python3
"""The planning benchmark (issue 12): runs bench_planning for every task of a profile (one OMPL
experiment per process: scene x problem x method@motion, all the profile's planners), resuming
from the runs already on disk, converts the OMPL logs with ompl_benchmark_statistics into Planner
Arena's SQLite database, and makes the tables and plot (make_planning_tables.py). Usage:
    run_planning.py --build BUILD [--profile smoke|default|full] [--results RESULTS] [--combos M@V,...]
    run_planning.py --profile P --list          the profile's tasks, one name per line
    run_planning.py --profile P --task K ...    task K alone (a Slurm array task; no tables)
    run_planning.py --profile P --tables-only   tables from the complete tasks (the missing are named)
Raw output: RESULTS/raw/PROFILE/planning/{logs,runs}/TASK.{log,csv} (+ TASK.json, the task's
parameters) and RESULTS/raw/PROFILE/planning/planning.db. A task whose three files exist with the
same parameters is not run again; every file is written atomically.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "lib"))
import results  # noqa: E402

PLANNERS = ["RRTConnect", "RRTstar", "PRM", "BITstar", "KPIECE1"]
# Profiles: problems as (scene, problem set, row); combos as method@motion (planning_context.h);
# self_collision: every method's states and motions also checked for self-collision by the exact
# self query (planning/checks.h), and every path certified with it.
PROFILES = {
    # CTest: a few seconds.
    "smoke": dict(problems=[("thin", "across-plate", 1)], planners=["RRTConnect", "PRM"], time=0.3, runs=2,
                  combos=["exact@certified", "fcl-capsules:16@ompl-discrete:0.05"], self_collision=True),
    # scripts/reproduce's default profile: about 3-4 minutes on 2 cores.
    "default": dict(problems=[("shelf", "reach-low", 1), ("wall-hole", "through-hole", 1),
                              ("thin", "across-plate", 1), ("thin", "across-wires", 1),
                              ("clutter-mesh", "random", 1)],
                    planners=PLANNERS, time=0.5, runs=2,
                    combos=["exact@certified", "exact@ompl-discrete:0.01", "fcl-capsules:16@ompl-discrete:0.01",
                            "fcl-octree:10:16@ompl-discrete:0.01", "fcl-mesh:200:refit@ompl-discrete:0.01"],
                    self_collision=True),
    # The paper's size: the first two problems of every stored set (14), 50 runs per combination, 1 s
    # each: 126 tasks of at most 5 x 50 s plus certification; 209 s a task on average here, about 7.3 h.
    "full": dict(problems=2, planners=PLANNERS, time=1.0, runs=50,
                 combos=["exact@certified", "exact@ompl-discrete:0.01", "exact@ompl-discrete:0.05",
                         "fcl-capsules:8@ompl-discrete:0.01", "fcl-capsules:16@ompl-discrete:0.01",
                         "fcl-octree:10:16@ompl-discrete:0.01", "fcl-octree:5:16@ompl-discrete:0.01",
                         "fcl-mesh:2000:refit@ompl-discrete:0.01", "bullet-gimpact:2000:refit@ompl-discrete:0.01"],
                 self_collision=True),
}


def all_problems(datasets, per_set=None):
    """(scene, kind, row) of every stored problem, or of the first per_set of each set."""
    out = []
    d = os.path.join(datasets, "problems")
    for f in sorted(os.listdir(d)):
        if f.endswith(".start.csv"):
            scene, kind = f[:-len(".start.csv")].split(".", 1)
            with open(os.path.join(d, f)) as fh:
                rows = sum(1 for line in fh if line.strip()) - 1
            out += [(scene, kind, r) for r in range(1, min(rows, per_set or rows) + 1)]
    return out


def task_name(scene, kind, row, combo):
    safe = combo.replace(":", "-").replace("@", "__")
    return "%s.%s.%d__%s" % (scene, kind, row, safe)


def planning_tasks(profile_name, combos=None):
    """The profile's tasks in a fixed order (problem-major, then combo), each {name, params}: the
    order --list prints and --task K indexes (scripts/slurm/submit's planning array)."""
    profile = PROFILES[profile_name]
    datasets = os.path.join(results.ROOT, "datasets")
    problems = (all_problems(datasets, profile["problems"]) if isinstance(profile["problems"], int)
                else profile["problems"])
    tasks = []
    for scene, kind, row in problems:
        for combo in combos or profile["combos"]:
            name = task_name(scene, kind, row, combo)
            method, motion = combo.split("@", 1)
            seed = zlib.crc32(name.encode()) % 2147483647 + 1  # fixed per task: reruns and resumes are reproducible
            tasks.append(dict(name=name, params=dict(
                scene=scene, problems=kind, row=row, method=method, motion=motion, planners=profile["planners"],
                time=profile["time"], runs=profile["runs"], seed=seed, self_collision=profile["self_collision"])))
    return tasks


def raw_dir(results_dir, profile_name):
    return os.path.join(results_dir, "raw", profile_name, "planning")


def task_files(raw, name):
    return (os.path.join(raw, "logs", name + ".log"), os.path.join(raw, "runs", name + ".csv"),
            os.path.join(raw, "runs", name + ".json"))


def task_complete(raw, task):
    """Its log, run table and sidecar (written last) exist, the sidecar with the same parameters."""
    log, runs, side = task_files(raw, task["name"])
    if not all(os.path.exists(p) for p in (log, runs, side)):
        return False
    try:
        with open(side) as f:
            return json.load(f).get("params") == task["params"]
    except (OSError, ValueError):
        return False


def run_task(build, raw, task):
    """Runs one task unless complete; True when it ran."""
    if task_complete(raw, task):
        return False
    for sub in ("logs", "runs"):
        os.makedirs(os.path.join(raw, sub), exist_ok=True)
    p = task["params"]
    datasets = os.path.join(results.ROOT, "datasets")
    log, runs, side = task_files(raw, task["name"])
    cmd = [os.path.join(build, "bin", "bench_planning"), "--scene", os.path.join(datasets, "scenes", p["scene"] + ".json"),
           "--problems", os.path.join(datasets, "problems", p["scene"] + "." + p["problems"]), "--row", str(p["row"]),
           "--problem-name", "%s:%d" % (p["problems"], p["row"]), "--method", p["method"], "--motion", p["motion"],
           "--planners", ",".join(p["planners"]), "--time", str(p["time"]), "--runs", str(p["runs"]),
           "--seed", str(p["seed"]), "--out-log", log, "--out-runs", runs]
    if p["self_collision"]:
        cmd.append("--self-collision")
    load = results.load_average()
    subprocess.run(cmd, check=True)
    # What produced the task (a run resumed across sessions may mix revisions; the tables list them).
    rev, dirty = results.source_state()
    results.write_atomically(side, json.dumps(dict(params=p, git_revision=rev, git_dirty=dirty,
                                                   bench_planning_sha256=results.sha256(cmd[0])[:16],
                                                   load_average_before=load,
                                                   load_average_after=results.load_average()), indent=1) + "\n")
    return True


def task_origins(raw, names):
    """{revision (binary): task count} over the tasks' sidecars; tasks run before sidecars recorded
    them count as 'unrecorded'."""
    out = {}
    for n in names:
        with open(task_files(raw, n)[2]) as f:
            side = json.load(f)
        key = "%s (bench_planning %s)" % (side.get("git_revision", "unrecorded"),
                                          side.get("bench_planning_sha256", "unrecorded"))
        out[key] = out.get(key, 0) + 1
    return out


def write_database(raw, names):
    """Planner Arena's database from these tasks' logs, atomically."""
    db = os.path.join(raw, "planning.db")
    fd, tmp = tempfile.mkstemp(dir=raw, prefix=".tmp-", suffix=".db")
    os.close(fd)
    os.remove(tmp)
    subprocess.run(["ompl_benchmark_statistics", "-d", tmp] + [task_files(raw, n)[0] for n in names],
                   check=True, stdout=subprocess.DEVNULL)
    os.replace(tmp, db)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default="build")
    ap.add_argument("--profile", default="default", choices=sorted(PROFILES))
    ap.add_argument("--results", default="results")
    ap.add_argument("--combos", help="comma-separated METHOD@MOTION, replacing the profile's")
    ap.add_argument("--list", action="store_true", help="print the profile's task names, one per line, and stop")
    ap.add_argument("--task", type=int, help="run task K of --list only (skipped when complete); no tables")
    ap.add_argument("--tables-only", action="store_true",
                    help="the database, tables and plots from the complete tasks (the sidecar names the missing)")
    args = ap.parse_args()
    profile = PROFILES[args.profile]
    tasks = planning_tasks(args.profile, args.combos.split(",") if args.combos else None)
    raw = raw_dir(args.results, args.profile)
    if args.list:
        print("\n".join(t["name"] for t in tasks))
        return
    if args.task is not None:
        if not 0 <= args.task < len(tasks):
            print("run_planning: --task %d: outside 0..%d (profile %s)" % (args.task, len(tasks) - 1, args.profile),
                  file=sys.stderr)
            sys.exit(2)
        ran = run_task(args.build, raw, tasks[args.task])
        print("run_planning: task %d (%s) %s" % (args.task, tasks[args.task]["name"], "done" if ran else
                                                  "already complete, skipped"), file=sys.stderr)
        return
    if not args.tables_only:
        if not os.access(os.path.join(args.build, "bin", "bench_planning"), os.X_OK):
            print("run_planning: %s/bin/bench_planning not found (build first)" % args.build, file=sys.stderr)
            sys.exit(2)
        started = time.time()
        for k, t in enumerate(tasks):
            if run_task(args.build, raw, t):
                print("run_planning: %d/%d tasks (%s), %.0f s" % (k + 1, len(tasks), t["name"], time.time() - started),
                      file=sys.stderr, flush=True)
    done = [t["name"] for t in tasks if task_complete(raw, t)]
    missing = [t["name"] for t in tasks if t["name"] not in done]
    if not done:
        print("run_planning: no complete task under %s" % raw, file=sys.stderr)
        sys.exit(1)
    write_database(raw, done)
    import make_planning_tables
    make_planning_tables.make(args.build, args.results, raw, done, args.profile, profile, missing=missing,
                              origins=task_origins(raw, done))


if __name__ == "__main__":
    main()
