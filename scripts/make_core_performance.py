#!/usr/bin/python3
"""results/tables/core_performance.*: the exact core's own figures (bench_exact) beside the issue 17
targets, and per query the callgrind instruction count and the (sub-arc, triangle) pairs reaching the
kernel (core_counts under callgrind: repeatable, unlike times on a shared machine).
    make_core_performance.py [--build BUILD] [--results DIR] [--profile smoke|default|full]
                             [--from-json] [--no-callgrind]
bench_exact's JSON goes to results/raw/PROFILE/core_performance.json (--from-json remakes the table
from it, callgrind included unless --no-callgrind); the callgrind counts to
results/raw/PROFILE/core_callgrind.json. Without valgrind the count columns stay empty and say so.
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "lib"))
import results  # noqa: E402

# Issue 17's targets (Release, bench_exact medians, this machine). Single-shot boolean teapot ≤ 2 µs,
# bunny ≤ 2.5 µs; distance ≤ 10 µs (teapot, flat caps); kernel ≤ 0.5 µs; batch ≥ 10⁶ configurations/s.
TARGET_US = {("collide", "teapot", "single_shot"): 2.0, ("collide", "bunny", "single_shot"): 2.5,
             ("distance", "teapot", "single_shot", "flat"): 10.0}
KERNEL_TARGET_US = 0.5
BATCH_TARGET = 1e6

# Benchmarks per profile (regular expressions for --benchmark_filter) and seconds per benchmark.
PROFILES = {
    "smoke": ("Exact/collide/teapot/flat/bvh/single_shot|BM_Kernel", "0.05"),
    "default": ("Exact/.*/bvh/.*|Exact/(collide|distance)/(teapot|bunny)/.*/nobvh/single_shot|Batch|BM_Kernel",
                "0.3"),
    "full": (".*", "1"),
}

# Callgrind runs: (scene, query, caps, traversal, queries). A small fixed number each (about a minute in
# all under valgrind, mostly loading the fixtures).
CALLGRIND = {
    "smoke": [("teapot", "collide", "flat", "bvh", 20), ("-", "kernel", "flat", "bvh", 512)],
    "default": [("teapot", "collide", "flat", "bvh", 200), ("teapot", "collide_query", "flat", "bvh", 200),
                ("teapot", "collide", "round", "bvh", 200), ("teapot", "distance", "flat", "bvh", 100),
                ("teapot", "distance", "round", "bvh", 100), ("bunny", "collide", "flat", "bvh", 200),
                ("bunny", "distance", "flat", "bvh", 100), ("bunny-69k", "collide", "flat", "bvh", 200),
                ("bunny-69k", "distance", "flat", "bvh", 100), ("teapot", "clearance", "flat", "bvh", 100),
                ("bunny-69k", "clearance", "flat", "bvh", 100), ("teapot", "collide", "flat", "nobvh", 10),
                ("teapot", "distance", "flat", "nobvh", 2),
                ("-", "kernel", "flat", "bvh", 4096)],
}
CALLGRIND["full"] = CALLGRIND["default"]
KERNEL_SYMBOL = "cdecom::distance_subarc_triangle("


def die(msg, who="make_core_performance"):
    """Bad input or a missing prerequisite: one line naming it, exit status 2."""
    print("%s: error: %s" % (who, msg), file=sys.stderr)
    sys.exit(2)


def parse_callgrind(path):
    """(total Ir, calls into the kernel) from a callgrind output file (name compression resolved)."""
    names, total, kernel_calls, pending = {}, None, 0, None
    with open(path) as f:
        for line in f:
            m = re.match(r"^c?fn=\((\d+)\)(?: (.*))?$", line.rstrip("\n"))
            if m:
                if m.group(2):
                    names[m.group(1)] = m.group(2)
                pending = m.group(1) if line.startswith("cfn=") else None
                continue
            if line.startswith("calls=") and pending is not None:
                if names.get(pending, "").startswith(KERNEL_SYMBOL):
                    kernel_calls += int(line.split("=", 1)[1].split()[0])
                pending = None
            elif line.startswith("totals:") or (line.startswith("summary:") and total is None):
                total = int(line.split(":", 1)[1].split()[0])
    if total is None:
        raise RuntimeError("%s: no totals line (not a callgrind output file?)" % path)
    return total, kernel_calls


def run_callgrind(build, runs):
    exe = os.path.join(build, "bin", "core_counts")
    if not shutil.which("valgrind"):
        return None, "valgrind not installed"
    if not os.path.exists(exe):
        return None, "%s missing (build the core_counts target)" % exe
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for k, (scene, query, caps, traversal, n) in enumerate(runs):
            out = os.path.join(tmp, "cg.out")
            print("make_core_performance: callgrind %d/%d: %s %s %s %s x%d" % (k + 1, len(runs), scene, query, caps,
                                                                           traversal, n), file=sys.stderr, flush=True)
            p = subprocess.run(["valgrind", "--tool=callgrind", "--instr-atstart=no",
                                "--toggle-collect=cdecom_measured_queries", "--callgrind-out-file=" + out, exe,
                                scene if scene != "-" else "teapot", query, caps, traversal, str(n)],
                               check=True, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
            if "not instrumented" in p.stdout:
                return None, "core_counts built without valgrind/callgrind.h (install valgrind: scripts/setup)"
            total, calls = parse_callgrind(out)
            rows.append({"scene": scene, "query": query, "caps": caps, "traversal": traversal, "queries": n,
                         "instructions": total, "kernel_calls": calls})
    return rows, None


def run_bench(build, profile, out_json):
    exe = os.path.join(build, "bin", "bench_exact")
    if not os.path.exists(exe):
        die("%s missing (build the bench_exact target)" % exe)
    flt, min_time = PROFILES[profile]
    os.makedirs(os.path.dirname(out_json), exist_ok=True)
    tmp = out_json + ".part"
    print("make_core_performance: bench_exact (%s, %s per benchmark)" % (profile, min_time), file=sys.stderr, flush=True)
    subprocess.run([exe, "--benchmark_filter=" + flt, "--benchmark_min_time=" + min_time,
                    "--benchmark_format=json", "--benchmark_out_format=json", "--benchmark_out=" + tmp],
                   check=True, stdout=subprocess.DEVNULL)
    os.replace(tmp, out_json)


def fmt(x, digits=3):
    return "" if x is None else ("%.*g" % (digits, x))


def rows_from_bench(bench, cg):
    """One row per benchmark: query, scene, caps, traversal, mode, median, mean, target, met, and the
    callgrind counts of the matching run."""
    cg_by_key = {}
    for r in cg or []:
        mode = {"collide": "single_shot", "collide_query": "query_only", "distance": "single_shot",
                "clearance": "single_shot"}.get(r["query"], "")
        query = "collide" if r["query"].startswith("collide") else r["query"]
        cg_by_key[(query, r["scene"], r["caps"], r["traversal"], mode)] = r
    rows = []
    for b in bench["benchmarks"]:
        if b.get("run_type") == "aggregate":
            continue
        name = b["name"]
        parts = name.split("/")
        unit = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}[b.get("time_unit", "ns")]
        if parts[0] == "Exact":
            _, query, scene, caps, traversal, mode = parts[:6]
            median, mean = b.get("median_us"), b["real_time"] * unit
            target = TARGET_US.get((query, scene, mode)) or TARGET_US.get((query, scene, mode, caps))
            if target is not None and traversal != "bvh":
                target = None
            figure, unit_s = median, "µs (median)"
            key = (query, scene, caps, traversal, mode)
        elif name.startswith("BM_Kernel"):
            query, scene, caps, traversal, mode = "kernel", "-", "-", "-", "pair"
            figure, mean, target, unit_s = b.get("median_us"), b["real_time"] * unit, KERNEL_TARGET_US, "µs (median)"
            key = ("kernel", "-", "flat", "bvh", "")
        elif "Batch" in name:
            # BM_Batch/teapot_all_cores/real_time, Batch100k/teapot/all_cores/process_time/real_time
            if name.startswith("BM_Batch/"):
                scene, mode = parts[1].split("_", 1)
            else:
                scene, mode = parts[1], "100k_" + parts[2]
            query, caps, traversal = "batch", "flat", "bvh"
            figure, mean, unit_s = b.get("configs_per_s"), None, "configurations/s"
            target = BATCH_TARGET if scene == "teapot" and mode.endswith("all_cores") else None
            key = None
        else:
            continue
        met = "" if target is None or figure is None else (
            "yes" if (figure >= target if query == "batch" else figure <= target) else "no")
        c = cg_by_key.get(key) if key else None
        rows.append([query, scene, caps, traversal, mode, fmt(figure), unit_s, fmt(mean),
                     "" if target is None else ("≥ %g" % target if query == "batch" else "≤ %g" % target), met,
                     "" if c is None else "%d" % round(c["instructions"] / c["queries"]),
                     "" if c is None else "%.1f" % (c["kernel_calls"] / c["queries"])])
    # Grouped by query (collide, distance, clearance, kernel, batch), in benchmark order within each.
    order = {"collide": 0, "distance": 1, "clearance": 2, "kernel": 3, "batch": 4}
    return sorted(rows, key=lambda r: order.get(r[0], 9))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(results.ROOT, "build"))
    ap.add_argument("--results", default=os.path.join(results.ROOT, "results"))
    ap.add_argument("--profile", default="default", choices=sorted(PROFILES))
    ap.add_argument("--from-json", action="store_true", help="reuse raw/PROFILE/core_performance.json")
    ap.add_argument("--no-callgrind", action="store_true")
    args = ap.parse_args()
    t0 = time.time()
    raw = os.path.join(args.results, "raw", args.profile)
    bench_json = os.path.join(raw, "core_performance.json")
    if not args.from_json:
        load_before = results.load_average()
        run_bench(args.build, args.profile, bench_json)
    else:
        load_before = None
    try:
        with open(bench_json) as f:
            bench = json.load(f)
    except (OSError, ValueError) as e:
        die("%s: %s" % (bench_json, e))
    cg, cg_note = (None, "not run (--no-callgrind)") if args.no_callgrind else run_callgrind(args.build, CALLGRIND[args.profile])
    if cg is not None:
        results.write_atomically(os.path.join(raw, "core_callgrind.json"), json.dumps(cg, indent=2) + "\n")
    columns = ["query", "scene", "caps", "traversal", "mode", "figure", "unit", "mean_us", "target", "meets_target",
               "callgrind_instructions_per_query", "kernel_pairs_per_query"]
    rows = rows_from_bench(bench, cg)
    stem = os.path.join(args.results, "tables", "core_performance")
    meta = results.provenance(args.build, extra={
        "profile": args.profile, "source": os.path.relpath(bench_json, results.ROOT),
        "bench_context": bench.get("context", {}), "load_average_before_bench": load_before,
        "callgrind": cg if cg is not None else cg_note,
        "targets": "issue 17: collide single-shot teapot <= 2 us, bunny <= 2.5 us; distance teapot flat <= 10 us; "
                   "kernel <= 0.5 us; batch teapot all cores >= 1e6 configurations/s"})
    results.write_table(stem, columns, rows, meta,
                        "The exact core (bench_exact, Google Benchmark, one run): single-shot = the one-call query "
                        "(validation, kinematics, the bounds it reads, the query), query_only = query on a prepared arm; medians over 2,000 seeded configurations; beside each "
                        "the issue 17 target and, from core_counts under callgrind, instructions and (sub-arc, "
                        "triangle) pairs reaching the kernel per query")
    print("make_core_performance: wrote %s.{csv,md,tex,meta.json} (%d rows) in %.0f s" %
          (os.path.relpath(stem, results.ROOT), len(rows), time.time() - t0), file=sys.stderr)


if __name__ == "__main__":
    main()
