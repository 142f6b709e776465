#!/usr/bin/python3
"""Checks that a pipeline run produced every expected table (CSV, Markdown, LaTeX, .meta.json with
provenance, the expected columns, rows for every method/configuration) and every plot (PNG, SVG).
Exit 1 with one line per problem. Usage: check_outputs.py --results DIR [--build BUILD --profile P]
No timing thresholds: only presence, shape and the published numbers carried beside ours."""
import argparse
import csv
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "lib"))
import bench  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--results", required=True)
    ap.add_argument("--build")
    ap.add_argument("--profile", default="smoke")
    args = ap.parse_args()
    problems = []
    tables = os.path.join(args.results, "tables")
    data = {}
    for stem, columns in bench.TABLES.items():
        for ext in ("csv", "md", "tex", "meta.json"):
            p = os.path.join(tables, stem + "." + ext)
            if not os.path.isfile(p) or os.path.getsize(p) == 0:
                problems.append("missing or empty: %s" % p)
        p = os.path.join(tables, stem + ".csv")
        if os.path.isfile(p):
            with open(p) as f:
                rows = list(csv.reader(f))
            if not rows or rows[0] != columns:
                problems.append("%s: columns %s, expected %s" % (p, rows[0] if rows else None, columns))
            elif len(rows) < 2:
                problems.append("%s: no data rows" % p)
            else:
                data[stem] = [dict(zip(rows[0], r)) for r in rows[1:]]
                for r in rows[1:]:
                    if len(r) != len(columns):
                        problems.append("%s: a row has %d cells, expected %d" % (p, len(r), len(columns)))
        p = os.path.join(tables, stem + ".meta.json")
        if os.path.isfile(p):
            with open(p) as f:
                meta = json.load(f)
            for key in ("git_revision", "date", "cpu_model", "cores", "profile", "datasets_sha256", "caption"):
                if key not in meta:
                    problems.append("%s: no '%s'" % (p, key))
    for stem in bench.PLOTS:
        for ext in ("png", "svg"):
            p = os.path.join(args.results, "plots", stem + "." + ext)
            if not os.path.isfile(p) or os.path.getsize(p) < 1000:
                problems.append("missing or empty plot: %s" % p)
    # Every method of Table IV has its three configurations in Tables II and III, and the
    # published figures stand beside the matching rows.
    if all(k in data for k in ("table2_teapot", "table3_bunny", "table4_random100")):
        methods = [r["method"] for r in data["table4_random100"]]
        for stem, first, paper in (("table2_teapot", 1, bench.PAPER_TABLE2), ("table3_bunny", 4, bench.PAPER_TABLE3)):
            for m in methods:
                got = sorted(int(r["config"]) for r in data[stem] if r["method"] == m)
                if got != [first, first + 1, first + 2]:
                    problems.append("%s: method %s has configs %s" % (stem, m, got))
            for r in data[stem]:
                if r["paper_algorithm"]:
                    want = paper[r["paper_algorithm"]][int(r["config"]) - first]
                    if float(r["paper_ms"]) != want:
                        problems.append("%s: %s config %s paper_ms %s, published %s" %
                                        (stem, r["method"], r["config"], r["paper_ms"], want))
            if not any(r["collision"] == "0" for r in data[stem] if r["method"] == "exact"):
                problems.append("%s: exact finds no free configuration" % stem)
        for r in data["table4_random100"]:
            if r["paper_algorithm"] and float(r["paper_mean_ms"]) != bench.PAPER_TABLE4[r["paper_algorithm"]]:
                problems.append("table4_random100: %s paper_mean_ms %s" % (r["method"], r["paper_mean_ms"]))
    if "accuracy_vs_resolution" in data:
        ex = [r for r in data["accuracy_vs_resolution"] if r["method"] == "exact"]
        if not ex:
            problems.append("accuracy_vs_resolution: no exact row")
        fams = {r["family"] for r in data["accuracy_vs_resolution"]}
        for fam in ("fcl-mesh", "bullet-gimpact", "ode-opcode", "cgal-points", "fcl-capsules", "fcl-octree", "exact"):
            if fam not in fams:
                problems.append("accuracy_vs_resolution: no %s rows" % fam)
    if "headline_ratios" in data:
        labels = " ".join(r["ratio"] for r in data["headline_ratios"])
        for want in ("fastest correct variant", "rebuild per configuration", "equal accuracy", "published CD-ECoM"):
            if want not in labels:
                problems.append("headline_ratios: no '%s' row" % want)
    if "headline_comparison" in data:
        rows = data["headline_comparison"]
        # Refit and the other bounding volumes change the time, never the answer.
        for r in rows:
            if r["verdicts_differ"] not in ("0", ""):
                problems.append("headline_comparison: %s differs from its rebuild on %s configurations"
                                % (r["method"], r["verdicts_differ"]))
        modes = {(r["family"], r["mode"]) for r in rows}
        for fam in ("fcl-mesh", "bullet-gimpact", "ode-opcode"):
            for mode in ("rebuild", "refit"):
                if (fam, mode) not in modes:
                    problems.append("headline_comparison: no %s %s row" % (fam, mode))
        if not any(r["best"] == "yes" for r in rows):
            problems.append("headline_comparison: no family's best variant named")
    if args.build:
        listing = subprocess.run([bench.bench_binary(args.build, "bench_methods"), "--profile", args.profile, "--list"],
                                 capture_output=True, text=True, check=True).stdout.split()
        if not listing:
            problems.append("bench_methods --list gave no points")
    for p in problems:
        print("check_outputs: " + p, file=sys.stderr)
    print("check_outputs: %s (%d problems)" % ("FAIL" if problems else "ok", len(problems)), file=sys.stderr)
    sys.exit(1 if problems else 0)


if __name__ == "__main__":
    main()
