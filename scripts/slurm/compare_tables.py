#!/usr/bin/python3
"""compare_tables.py A B: every table CSV under A/tables (and every validation CSV under
A/validation) exists under B with the same columns and the same rows, timing columns aside (times
differ from run to run; counts, verdicts, errors and sizes must not). Exit 1 naming each difference."""
import csv
import glob
import os
import re
import sys

# Columns that hold times, or are decided by times (a ratio of times, the fastest variant).
TIMING = re.compile(r"(_ms|_us)(_|$)|seconds|^value$|ratio_to_exact$|^best$")
# headline_ratios names each family's fastest correct variant in its ratio and numerator. A planner
# stops at a time limit: what it solves, how long its paths are and how many checks it makes all
# follow from the machine's speed, so the planning summary compares its rows (which scene, planner,
# method, motion, limit, problems and runs), not their outcomes.
TIMING_IN = {"headline_ratios.csv": {"ratio", "numerator"},
             "planning_summary.csv": {"solved %", "correct %", "wrong paths", "fails where exact solves",
                                      "time median s", "time q1 s", "time q3 s", "length median",
                                      "collision checks median", "checking share %"}}


def load(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    decided = TIMING_IN.get(os.path.basename(path), set())
    keep = [k for k, c in enumerate(rows[0]) if not TIMING.search(c) and c not in decided] if rows else []
    return [[r[k] if k < len(r) else None for k in keep] for r in rows]


def main():
    a, b = sys.argv[1], sys.argv[2]
    files = sorted(glob.glob(os.path.join(a, "tables", "*.csv")) + glob.glob(os.path.join(a, "validation", "*.csv")))
    if not files:
        sys.exit("compare_tables: no tables under %s" % a)
    problems = []
    for pa in files:
        rel = os.path.relpath(pa, a)
        pb = os.path.join(b, rel)
        if not os.path.isfile(pb):
            problems.append("%s: missing under %s" % (rel, b))
            continue
        ra, rb = load(pa), load(pb)
        if ra[:1] != rb[:1]:
            problems.append("%s: columns differ" % rel)
        elif len(ra) != len(rb):
            problems.append("%s: %d rows vs %d" % (rel, len(ra) - 1, len(rb) - 1))
        else:
            for k, (x, y) in enumerate(zip(ra, rb)):
                if x != y:
                    problems.append("%s: row %d differs: %s vs %s" % (rel, k, x, y))
                    break
    for p in problems:
        print("compare_tables: " + p, file=sys.stderr)
    if problems:
        sys.exit(1)
    print("compare_tables: %d tables equal (timing columns aside)" % len(files), file=sys.stderr)


if __name__ == "__main__":
    main()
