#!/usr/bin/python3
"""Fault tolerance of the benchmark pipeline (issue 16, item 4): run the smoke profile once
uninterrupted, then kill a second run with SIGTERM or SIGKILL at fixed offsets (the whole process
group, as a terminal's kill would), checking after each kill that no visible result file is corrupt
or half-written; restart until it completes and compare its tables with the uninterrupted run's,
timing columns aside. No timing thresholds: the offsets only decide where the kills land.
    kill_restart.py BUILD SRC
"""
import csv
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

# Measured columns (milliseconds, microseconds, ratios of times) and the ones chosen by timing
# (the headline's "best" variant, a ratio's "numerator" family member): they differ between any two
# runs. Rows are compared as sets, since a table may be ordered by time. Every other cell must be
# identical.
TIMING = re.compile(r"(_ms|_us|_s)(_|$)|^value$|ratio|seconds|fastest|speedup|load|^best$|^numerator$")
KILLS = [(signal.SIGTERM, 3.0), (signal.SIGKILL, 6.0), (signal.SIGKILL, 12.0), (signal.SIGTERM, 20.0)]


class Failure(Exception):
    pass


def fail(msg):
    raise Failure(msg)


def must_fail(what, f):
    """The checks themselves can fail (a planted half-written table, a changed verdict)."""
    try:
        f()
    except Failure:
        return
    raise Failure("the check missed " + what)


def pipeline(build, src, results):
    return ["/usr/bin/python3", os.path.join(src, "scripts", "pipeline.py"), "--profile", "smoke", "--build", build,
            "--results", results, "--skip-renders"]


def check_files(results):
    """Every visible file parses (CSV with a constant column count, JSON, non-empty PNG/SVG)."""
    for dirpath, _, names in os.walk(results):
        for name in names:
            if name.startswith("."):
                continue  # temporary files of an interrupted atomic write: never read as results
            path = os.path.join(dirpath, name)
            if os.path.getsize(path) == 0:
                fail("empty file " + path)
            if name.endswith(".csv"):
                with open(path, newline="") as f:
                    rows = list(csv.reader(f))
                if not rows or any(len(r) != len(rows[0]) for r in rows):
                    fail("ragged or empty CSV " + path)
            elif name.endswith(".json"):
                try:
                    with open(path) as f:
                        json.load(f)
                except ValueError as e:
                    fail("corrupt JSON %s: %s" % (path, e))


def tables(results):
    out = {}
    d = os.path.join(results, "tables")
    for name in sorted(os.listdir(d)) if os.path.isdir(d) else []:
        if name.endswith(".csv"):
            with open(os.path.join(d, name), newline="") as f:
                rows = list(csv.reader(f))
            keep = [i for i, c in enumerate(rows[0]) if not TIMING.search(c)]
            out[name] = [[rows[0][i] for i in keep]] + sorted([r[i] for i in keep] for r in rows[1:])
    return out


def main():
    build, src = sys.argv[1], sys.argv[2]
    work = tempfile.mkdtemp(prefix="cdecom-kill-restart-")
    try:
        ref, run = os.path.join(work, "reference"), os.path.join(work, "interrupted")
        subprocess.run(pipeline(build, src, ref), check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        check_files(ref)
        kills = 0
        for sig, offset in KILLS:
            p = subprocess.Popen(pipeline(build, src, run), start_new_session=True, stdout=subprocess.DEVNULL,
                                 stderr=subprocess.DEVNULL)
            try:
                p.wait(timeout=offset)
                break  # finished before this offset: nothing left to interrupt
            except subprocess.TimeoutExpired:
                os.killpg(p.pid, sig)
                p.wait()
                kills += 1
            check_files(run)
            print("kill_restart: %s at %.0f s: results consistent" % (signal.Signals(sig).name, offset), file=sys.stderr)
        subprocess.run(pipeline(build, src, run), check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        check_files(run)
        compare(tables(ref), tables(run))
        if kills == 0:
            fail("the pipeline finished before the first kill: nothing was tested")
        table = os.path.join(run, "tables", "table2_teapot.csv")
        with open(table) as f:
            text = f.read()
        rows = list(csv.reader(text.splitlines()))
        col = rows[0].index("collision")
        rows[1][col] = "1" if rows[1][col] == "0" else "0"
        with open(table, "w", newline="") as f:
            csv.writer(f, lineterminator="\n").writerows(rows)
        must_fail("a changed verdict", lambda: compare(tables(ref), tables(run)))
        with open(table, "w") as f:
            f.write(text[: text.rindex(",", 0, len(text) * 2 // 3)])  # cut inside a row, as a killed plain write
        must_fail("a half-written table", lambda: check_files(run))
        print("kill_restart: ok (%d kills, %d tables identical apart from timing; the checks catch a changed "
              "verdict and a half-written table)" % (kills, len(tables(ref))), file=sys.stderr)
    except Failure as e:
        print("kill_restart: FAIL: %s" % e, file=sys.stderr)
        sys.exit(1)
    finally:
        shutil.rmtree(work, ignore_errors=True)


def compare(a, b):
    if sorted(a) != sorted(b):
        fail("different tables: %s vs %s" % (sorted(a), sorted(b)))
    for name in a:
        if len(a[name]) != len(b[name]):
            fail("%s: %d rows, the uninterrupted run %d" % (name, len(b[name]) - 1, len(a[name]) - 1))
        for x, y in zip(a[name], b[name]):
            if x != y:
                cols = [c for c, u, v in zip(a[name][0], x, y) if u != v]
                fail("%s differs from the uninterrupted run in %s: %s vs %s" % (name, ", ".join(cols), y, x))


if __name__ == "__main__":
    main()
