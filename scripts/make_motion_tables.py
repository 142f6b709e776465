#!/usr/bin/python3
"""Motion tables and plot (issue 10 item 6) from bench_motion's JSON: runs the benchmark unless
--from-json is given, then writes RESULTS/tables/motion_checks.{csv,md,tex,meta.json} through
results.write_table (provenance sidecar) and RESULTS/plots/motion_missed_vs_time.{png,svg}. Usage:
    make_motion_tables.py --build BUILD [--profile smoke|default|full] [--results RESULTS] [--from-json FILE]
"""
import argparse
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "lib"))
import results  # noqa: E402

COLUMNS = ["scene", "set", "caps", "method", "motions", "truth collide", "truth free", "truth unresolved",
           "missed", "false alarms", "false alarms near contact", "median us", "q1 us", "q3 us",
           "median queries", "mean queries"]


def fmt(v, digits=3):
    return ("%.*g" % (digits, v)) if isinstance(v, float) else str(v)


def plot(rows, plots):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    methods = sorted({r["method"] for r in rows})
    fig, ax = plt.subplots(figsize=(7.5, 4.6))
    for m in methods:
        sel = [r for r in rows if r["method"] == m]
        xs = [max(r["median_us"], 1e-3) for r in sel]
        ys = [100.0 * r["missed"] / max(1, r["truth_collide"]) for r in sel]
        ax.scatter(xs, ys, label=m, marker="*" if m == "certified" else "o", s=70 if m == "certified" else 30)
    ax.set_xscale("log")
    ax.set_xlabel("median time per motion (µs, single-shot, this machine)")
    ax.set_ylabel("collisions missed (% of ground-truth collisions)")
    ax.set_title("Motion checks: missed collisions against time (one point per scene × motion set)")
    ax.legend(fontsize=7)
    ax.grid(alpha=0.3)
    results.save_figure(fig, plots, "motion_missed_vs_time")
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default="build")
    ap.add_argument("--profile", default="default", choices=["smoke", "default", "full"])
    ap.add_argument("--results", default="results")
    ap.add_argument("--from-json")
    args = ap.parse_args()
    raw = args.from_json
    if raw is None:
        raw = os.path.join(args.results, "raw", args.profile, "motion.json")
        os.makedirs(os.path.dirname(raw), exist_ok=True)
        print("make_motion_tables: running bench_motion --profile %s" % args.profile, file=sys.stderr)
        load_before = results.load_average()
        subprocess.run([os.path.join(args.build, "bin", "bench_motion"), "--profile", args.profile, "--out", raw],
                       check=True)
        load_after = results.load_average()
    else:
        load_before = load_after = None
    with open(raw) as f:
        data = json.load(f)
    rows = data["rows"]
    table = [[r["scene"], r["set"], r["caps"], r["method"], r["motions"], r["truth_collide"], r["truth_free"],
              r["truth_unresolved"], r["missed"], r["false_alarms"], r["false_alarms_near_contact"],
              fmt(r["median_us"]), fmt(r["q1_us"]), fmt(r["q3_us"]), fmt(r["median_queries"]),
              fmt(r["mean_queries"])] for r in rows]
    meta = results.provenance(args.build, extra={
        "source": "bench_motion --profile " + data["profile"], "raw": os.path.relpath(raw, args.results),
        "profile": data["profile"], "load_average_before": load_before, "load_average_after": load_after,
        "reference": "groundtruth/motion_oracle.h (CGAL oracle brackets at steps 1/64, motion bound between; "
                     "unresolved motions excluded from missed and false alarms)",
        "seeds": {"random-short": 2026, "random-long": 2027, "thin": 2028, "grazing": 2029}})
    tables = os.path.join(args.results, "tables")
    os.makedirs(tables, exist_ok=True)
    results.write_table(os.path.join(tables, "motion_checks"), COLUMNS, table, meta,
                        "Motion checks against the motion ground truth: certified and discrete:R[:METHOD] "
                        "(times single-shot per motion on this machine; the sidecar records the load)")
    plot(rows, os.path.join(args.results, "plots"))
    print("make_motion_tables: wrote %s/motion_checks.* and plots/motion_missed_vs_time.*" % tables, file=sys.stderr)


if __name__ == "__main__":
    main()
