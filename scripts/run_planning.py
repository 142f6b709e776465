#!/usr/bin/python3
"""The planning benchmark (issue 12): runs bench_planning for every task of a profile (one OMPL
experiment per process: scene x problem x method@motion, all the profile's planners), resuming
from the runs already on disk, converts the OMPL logs with ompl_benchmark_statistics into Planner
Arena's SQLite database, and makes the tables and plot (make_planning_tables.py). Usage:
    run_planning.py --build BUILD [--profile smoke|default|full] [--results RESULTS] [--combos M@V,...]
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
    # each: at most 14 x 7 x 5 x 50 s, about 7 h (planners that stop at a solution take less).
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


def run_tasks(args, profile):
    datasets = os.path.join(results.ROOT, "datasets")
    raw = os.path.join(args.results, "raw", args.profile, "planning")
    for sub in ("logs", "runs"):
        os.makedirs(os.path.join(raw, sub), exist_ok=True)
    problems = (all_problems(datasets, profile["problems"]) if isinstance(profile["problems"], int)
                else profile["problems"])
    combos = args.combos.split(",") if args.combos else profile["combos"]
    tasks = [(p, c) for p in problems for c in combos]
    binary = os.path.join(args.build, "bin", "bench_planning")
    started = time.time()
    for k, ((scene, kind, row), combo) in enumerate(tasks):
        name = task_name(scene, kind, row, combo)
        method, motion = combo.split("@", 1)
        seed = zlib.crc32(name.encode()) % 2147483647 + 1  # fixed per task: reruns and resumes are reproducible
        params = dict(scene=scene, problems=kind, row=row, method=method, motion=motion,
                      planners=profile["planners"], time=profile["time"], runs=profile["runs"], seed=seed,
                      self_collision=profile["self_collision"])
        log, runs, side = (os.path.join(raw, "logs", name + ".log"), os.path.join(raw, "runs", name + ".csv"),
                           os.path.join(raw, "runs", name + ".json"))
        if all(os.path.exists(p) for p in (log, runs, side)):
            with open(side) as f:
                if json.load(f).get("params") == params:
                    continue
        cmd = [binary, "--scene", os.path.join(datasets, "scenes", scene + ".json"),
               "--problems", os.path.join(datasets, "problems", scene + "." + kind), "--row", str(row),
               "--problem-name", "%s:%d" % (kind, row), "--method", method, "--motion", motion,
               "--planners", ",".join(profile["planners"]), "--time", str(profile["time"]),
               "--runs", str(profile["runs"]), "--seed", str(seed), "--out-log", log, "--out-runs", runs]
        if profile["self_collision"]:
            cmd.append("--self-collision")
        load = results.load_average()
        subprocess.run(cmd, check=True)
        results.write_atomically(side, json.dumps(dict(params=params, load_average_before=load,
                                                       load_average_after=results.load_average()), indent=1) + "\n")
        print("run_planning: %d/%d tasks (%s), %.0f s" % (k + 1, len(tasks), name, time.time() - started),
              file=sys.stderr, flush=True)
    names = [task_name(s, kd, r, c) for (s, kd, r), c in tasks]
    # Planner Arena's database from this profile's logs, atomically.
    db = os.path.join(raw, "planning.db")
    fd, tmp = tempfile.mkstemp(dir=raw, prefix=".tmp-", suffix=".db")
    os.close(fd)
    os.remove(tmp)
    subprocess.run(["ompl_benchmark_statistics", "-d", tmp] + [os.path.join(raw, "logs", n + ".log") for n in names],
                   check=True, stdout=subprocess.DEVNULL)
    os.replace(tmp, db)
    return raw, names


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default="build")
    ap.add_argument("--profile", default="default", choices=sorted(PROFILES))
    ap.add_argument("--results", default="results")
    ap.add_argument("--combos", help="comma-separated METHOD@MOTION, replacing the profile's")
    args = ap.parse_args()
    profile = PROFILES[args.profile]
    raw, names = run_tasks(args, profile)
    import make_planning_tables
    make_planning_tables.make(args.build, args.results, raw, names, args.profile, profile)


if __name__ == "__main__":
    main()
