#!/usr/bin/python3
"""results/tables/exactness_summary.*: every method against the certified oracle, gathered from the
`cdecom validate` summaries in results/validation/ (one row per scene, set, cap model and method)."""
import csv
import glob
import json
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "lib"))
import results  # noqa: E402

NAME = re.compile(r"validation-(?P<scene>[^-]+)-(?P<set>.+)-(?P<caps>flat|round)-summary\.csv$")


def fmt_rate(x):
    return "" if x in ("", None) else "%.3g %%" % (100 * float(x))


def fmt_err(x):
    return "–" if x in ("", None) else "%.2g" % float(x)


def main():
    # make_exactness_summary.py [BUILD] [--results DIR]: DIR (default the tree's results/) holds
    # validation/ and receives tables/ (a Slurm run may write elsewhere: scripts/slurm/submit).
    argv = sys.argv[1:]
    results_dir = os.path.join(results.ROOT, "results")
    if "--results" in argv:
        k = argv.index("--results")
        results_dir = os.path.abspath(argv[k + 1])
        del argv[k:k + 2]
    build = argv[0] if argv else os.path.join(results.ROOT, "build")
    # Arm against object only: the self-collision runs (validation-self-*) have their own table
    # (make_self_collision_table.py) and columns.
    files = sorted(f for f in glob.glob(os.path.join(results_dir, "validation", "validation-*-summary.csv"))
                   if not os.path.basename(f).startswith("validation-self-"))
    if not files:
        sys.exit("make_exactness_summary: no results/validation/*-summary.csv (run cdecom validate first)")
    columns = ["scene", "set", "caps", "method", "configs", "oracle_collide", "unresolved", "false_negative",
               "false_positive", "FN_rate", "FP_rate", "max_distance_error_m"]
    rows, sources = [], []
    for path in files:
        m = NAME.search(os.path.basename(path))
        if not m:
            sys.exit("make_exactness_summary: %s: unexpected file name" % path)
        with open(path, newline="") as f:
            reader = csv.DictReader(f)
            missing = {"method", "configs", "oracle_collide", "oracle_unresolved", "false_negative", "false_positive",
                       "false_negative_rate", "false_positive_rate", "max_distance_error"} - set(reader.fieldnames or [])
            if missing:
                sys.exit("make_exactness_summary: %s: missing columns %s" % (path, ", ".join(sorted(missing))))
            for r in reader:
                rows.append([m["scene"], m["set"], m["caps"], r["method"], r["configs"], r["oracle_collide"],
                             r["oracle_unresolved"], r["false_negative"], r["false_positive"],
                             fmt_rate(r["false_negative_rate"]), fmt_rate(r["false_positive_rate"]),
                             fmt_err(r["max_distance_error"])])
        sources.append(os.path.relpath(path, results.ROOT))
    stem = os.path.join(results_dir, "tables", "exactness_summary")
    meta = results.provenance(build, extra={"sources": sources})
    results.write_table(stem, columns, rows, meta,
                        "Every method against the certified CGAL oracle (cdecom validate): false negatives and "
                        "positives per scene, configuration set and cap model; distance error to the certified bracket")
    print("make_exactness_summary: wrote %s.{csv,md,tex,meta.json} from %d summaries" %
          (os.path.relpath(stem, results.ROOT), len(files)), file=sys.stderr)


if __name__ == "__main__":
    main()
