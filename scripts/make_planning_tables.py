#!/usr/bin/python3
"""Planning tables and plot (issue 12 item 6) from bench_planning's run tables: writes
RESULTS/tables/planning_summary.{csv,md,tex,meta.json} (one row per scene x planner x method@motion)
and RESULTS/plots/planning_success_vs_time.{png,svg} and planning_time_breakdown.{png,svg}. Called by run_planning.py; alone:
    make_planning_tables.py --raw RESULTS/raw/PROFILE/planning [--build BUILD] [--results RESULTS]
"""
import argparse
import csv
import glob
import json
import os
import statistics
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "lib"))
import results  # noqa: E402

COLUMNS = ["scene", "planner", "method", "motion", "self collision", "time limit s", "problems", "runs",
           "solved %", "correct %", "wrong paths", "fails where exact solves", "time median s", "time q1 s",
           "time q3 s", "length median", "collision checks median", "checking share %"]
EXACT = ("exact", "certified")


def quartiles(xs):
    if not xs:
        return None, None, None
    if len(xs) == 1:
        return xs[0], xs[0], xs[0]
    q = statistics.quantiles(xs, n=4, method="inclusive")
    return q[0], statistics.median(xs), q[2]


def fmt(v, digits=3):
    if v is None:
        return ""
    return ("%.*g" % (digits, v)) if isinstance(v, float) else str(v)


def read_runs(raw, names=None):
    files = ([os.path.join(raw, "runs", n + ".csv") for n in names] if names
             else sorted(glob.glob(os.path.join(raw, "runs", "*.csv"))))
    rows = []
    for path in files:
        with open(path) as f:
            rows += list(csv.DictReader(f))
    for r in rows:
        r["solved"] = r["exact_solution"] == "1"
        r["correct"] = r["solved"] and r["certified_correct"] == "1"
        for k in ("time", "checking_time", "time_limit"):
            r[k] = float(r[k])
        r["collision_checks"] = int(r["collision_checks"])
        r["length"] = float(r["length"]) if r["length"] else None
    return rows


def summarize(rows):
    groups = {}
    for r in rows:
        groups.setdefault((r["scene"], r["planner"], r["method"], r["motion"]), []).append(r)
    solved_by = {}  # (scene, problem, planner, method, motion) -> any run solved
    for r in rows:
        key = (r["scene"], r["problem"], r["planner"], r["method"], r["motion"])
        solved_by[key] = solved_by.get(key, False) or r["solved"]
    table, records = [], []
    for (scene, planner, method, motion), rs in sorted(groups.items()):
        n = len(rs)
        solved = [r for r in rs if r["solved"]]
        problems = sorted({r["problem"] for r in rs})
        fails = sum(1 for p in problems
                    if solved_by.get((scene, p, planner) + EXACT) and not solved_by[(scene, p, planner, method, motion)])
        q1, med, q3 = quartiles(sorted(r["time"] for r in solved))
        lengths = sorted(r["length"] for r in solved if r["length"] is not None)
        checks = sorted(r["collision_checks"] for r in rs)
        total_time = sum(r["time"] for r in rs)
        rec = dict(scene=scene, planner=planner, method=method, motion=motion, self_collision=rs[0]["self_collision"],
                   time_limit=rs[0]["time_limit"], problems=len(problems), runs=n,
                   solved_pct=100.0 * len(solved) / n, correct_pct=100.0 * sum(r["correct"] for r in rs) / n,
                   wrong=sum(1 for r in solved if not r["correct"]), fails_where_exact_solves=fails,
                   time_q1=q1, time_median=med, time_q3=q3,
                   length_median=statistics.median(lengths) if lengths else None,
                   checks_median=statistics.median(checks),
                   checking_share_pct=100.0 * sum(r["checking_time"] for r in rs) / total_time if total_time else None)
        records.append(rec)
        table.append([scene, planner, method, motion, rec["self_collision"], fmt(rec["time_limit"]), len(problems), n,
                      fmt(rec["solved_pct"]), fmt(rec["correct_pct"]), rec["wrong"], fails, fmt(med), fmt(q1),
                      fmt(q3), fmt(rec["length_median"]), fmt(float(rec["checks_median"])),
                      fmt(rec["checking_share_pct"])])
    return table, records


def plot(rows, plots):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    scenes = sorted({r["scene"] for r in rows})
    combos = sorted({(r["method"], r["motion"]) for r in rows})
    fig, axes = plt.subplots(1, len(scenes), figsize=(3.6 * len(scenes), 3.6), squeeze=False, sharey=True)
    # Planners may overrun their limit by one check; optimizing ones (RRT*, PRM, BIT*) report their whole time.
    longest = max(r["time"] for r in rows) * 1.001
    ts = [longest * (10 ** (k / 20.0 - 3)) for k in range(0, 61)]  # 1e-3 .. 1 x the longest run
    for ax, scene in zip(axes[0], scenes):
        for i, combo in enumerate(combos):
            rs = [r for r in rows if r["scene"] == scene and (r["method"], r["motion"]) == combo]
            if not rs:
                continue
            solved = [100.0 * sum(1 for r in rs if r["solved"] and r["time"] <= t) / len(rs) for t in ts]
            correct = [100.0 * sum(1 for r in rs if r["correct"] and r["time"] <= t) / len(rs) for t in ts]
            line, = ax.plot(ts, solved, label="%s @ %s solved" % combo)
            ax.plot(ts, correct, linestyle="--", color=line.get_color(), label="%s @ %s correct" % combo)
        ax.set_xscale("log")
        ax.set_title(scene, fontsize=9)
        ax.set_xlabel("time (s)")
        ax.grid(alpha=0.3)
    axes[0][0].set_ylabel("% of runs (all planners)")
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, fontsize=6, loc="lower center", ncol=2, bbox_to_anchor=(0.5, -0.12 - 0.035 * len(combos)))
    fig.suptitle("Planning: runs solved (solid) and certified correct (dashed) by the planner's reported time "
                 "(optimizing planners use their whole limit)", fontsize=9)
    results.save_figure(fig, plots, "planning_success_vs_time")
    plt.close(fig)


def plot_breakdown(rows, plots):
    """Mean planning time per run, split into collision checking and the rest, per scene and combo."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    scenes = sorted({r["scene"] for r in rows})
    combos = sorted({(r["method"], r["motion"]) for r in rows})
    fig, axes = plt.subplots(1, len(scenes), figsize=(3.6 * len(scenes), 3.8), squeeze=False, sharey=True)
    for ax, scene in zip(axes[0], scenes):
        check, rest = [], []
        for combo in combos:
            rs = [r for r in rows if r["scene"] == scene and (r["method"], r["motion"]) == combo]
            n = max(1, len(rs))
            c = sum(r["checking_time"] for r in rs) / n
            check.append(c)
            rest.append(max(0.0, sum(r["time"] for r in rs) / n - c))
        xs = list(range(len(combos)))
        ax.bar(xs, check, color="#d62728", label="collision checking")
        ax.bar(xs, rest, bottom=check, color="0.7", label="rest of the planner")
        ax.set_xticks(xs)
        ax.set_xticklabels(["%s\n@%s" % c for c in combos], rotation=60, ha="right", fontsize=6)
        ax.set_title(scene, fontsize=9)
        ax.grid(axis="y", alpha=0.3)
    axes[0][0].set_ylabel("mean time per run (s, all planners)")
    axes[0][0].legend(fontsize=7)
    fig.suptitle("Planning time per run: collision checking and the rest", fontsize=10)
    results.save_figure(fig, plots, "planning_time_breakdown")
    plt.close(fig)


def make(build, results_dir, raw, names=None, profile_name=None, profile=None, missing=(), origins=None):
    rows = read_runs(raw, names)
    if not rows:
        sys.exit("make_planning_tables: no runs under %s" % raw)
    table, records = summarize(rows)
    extra = {"source": "bench_planning via scripts/run_planning.py", "raw": os.path.relpath(raw, results_dir),
             "planner_arena_db": os.path.relpath(os.path.join(raw, "planning.db"), results_dir),
             "definitions": "solved: an exact solution within the time limit; correct: solved and every edge of the "
                            "returned path certified free by the certified motion test; wrong paths: solved, not "
                            "correct; fails where exact solves: problems where exact@certified with the same planner "
                            "solved a run and this method solved none; time quartiles over solved runs; checking "
                            "share: time in state and motion checks over planning time, all runs; ompl-discrete:R is "
                            "OMPL's longestValidSegmentFraction (of the state space's extent); a problem whose start "
                            "or goal the method rejects (free by the exact reference, inside the method's conservative "
                            "model: rejected_endpoints) has all its runs unsolved, with no planning time"}
    # Runs written before bench_planning had the status column have none (they ran their planners).
    rejected = sorted({"%s %s %s@%s: %s" % (r["scene"], r["problem"], r["method"], r["motion"], r["status"])
                       for r in rows if r.get("status") in ("Invalid start", "Invalid goal")})
    extra["rejected_endpoints"] = rejected
    # A partial run (tasks still missing) says so in its sidecar and caption, never silently.
    extra["tasks_done"], extra["tasks_missing"] = len(names) if names else None, list(missing)
    if origins:
        extra["task_origins"] = origins
    if profile_name:
        extra["profile"] = profile_name
        extra["profile_settings"] = profile
    meta = results.provenance(build, extra=extra)
    tables = os.path.join(results_dir, "tables")
    os.makedirs(tables, exist_ok=True)
    results.write_table(os.path.join(tables, "planning_summary"), COLUMNS, table, meta,
                        "Planning with OMPL: each method as the validity checker, motions certified or discrete; "
                        "every returned path certified (self-collision %s; with it on, every method's states and "
                        "motions and the certification also count self-collision, by the exact self query)"
                        % "/".join(sorted({row[4] for row in table})) +
                        ("; partial: %d of %d tasks, the missing named in the sidecar" %
                         (len(names), len(names) + len(missing)) if missing else ""))
    results.write_atomically(os.path.join(tables, "planning_summary.records.json"), json.dumps(records, indent=1) + "\n")
    plot(rows, os.path.join(results_dir, "plots"))
    plot_breakdown(rows, os.path.join(results_dir, "plots"))
    print("make_planning_tables: wrote %s/planning_summary.* and plots/planning_{success_vs_time,time_breakdown}.*" % tables,
          file=sys.stderr)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--raw", required=True)
    ap.add_argument("--build", default="build")
    ap.add_argument("--results", default="results")
    args = ap.parse_args()
    make(args.build, args.results, args.raw)


if __name__ == "__main__":
    main()
