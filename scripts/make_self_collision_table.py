#!/usr/bin/python3
"""Self-collision results for the default arm (motion-and-planning.md §4; README "Self-collision"):
  1. cdecom validate --self-collision, both caps, random:10000 and near:2000 at bands 1e-3 and 1e-6
     (exact and the baselines' self versions against the self oracle) -> RESULTS/validation/validation-self-*;
  2. bench_exact's arc-arc kernel and whole-arm self queries -> RESULTS/raw/PROFILE/self_collision.json;
  3. RESULTS/tables/self_collision.{csv,md,tex,meta.json}: per cap model, the share of random
     configurations that self-collide per section pair (the pair of the closest colliding pair),
     misclassified and unresolved counts against the oracle, and median query times;
  4. RESULTS/tables/self_collision_methods.{csv,md,tex,meta.json}: per cap model and method (exact,
     capsule chains and tessellations at several resolutions), false alarms and misses per set and
     the median time of one self query (set_configuration + self_collide) on the random set.
Usage: make_self_collision_table.py --build BUILD [--profile default] [--results RESULTS]
Timed steps run one after another; every file is written atomically.
"""
import argparse
import csv
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "lib"))
import results  # noqa: E402

ARM = os.path.join(results.ROOT, "datasets", "arms", "octarm.json")
SETS = [("random:10000", "random10000"), ("near:2000:1e-3", "near2000-1e-3"), ("near:2000:1e-6", "near2000-1e-6")]
COLUMNS = ["caps", "configs", "self_colliding", "share_pct", "pair_1_2", "pair_2_3", "pair_1_3",
           "misclassified_random", "misclassified_near_1e-3", "misclassified_near_1e-6",
           "unresolved_random", "unresolved_near_1e-3", "unresolved_near_1e-6",
           "self_collide_median_us", "self_distance_median_us", "arc_arc_kernel_median_us"]


# The baselines' self versions per profile (fcl-octree's is its capsule chain's: not repeated).
# fcl-mesh builds per-section FCL models per query (tens of ms at 2000 triangles per section), so
# the default profile keeps its coarsest resolution.
METHODS = {"smoke": ["exact", "fcl-capsules:4", "fcl-capsules:16", "fcl-mesh:500"],
           "default": ["exact", "fcl-capsules:4", "fcl-capsules:16", "fcl-capsules:64", "fcl-mesh:500"],
           "full": ["exact", "fcl-capsules:4", "fcl-capsules:16", "fcl-capsules:64", "fcl-mesh:500", "fcl-mesh:2000",
                    "fcl-mesh:8000"]}
METHOD_COLUMNS = ["caps", "method", "fp_random", "fn_random", "fp_near_1e-3", "fn_near_1e-3", "fp_near_1e-6",
                  "fn_near_1e-6", "conservative_flat", "median_us_random"]


def fmt(v):
    return "" if v is None else "%.3g" % v


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default="build")
    ap.add_argument("--profile", default="default")
    ap.add_argument("--results", default=os.path.join(results.ROOT, "results"))
    args = ap.parse_args()
    cdecom = os.path.join(args.build, "bin", "cdecom")
    bench = os.path.join(args.build, "bin", "bench_exact")
    for p in (cdecom, bench):
        if not os.path.exists(p):
            print("make_self_collision_table: %s not found (build first)" % p, file=sys.stderr)
            sys.exit(2)
    vdir = os.path.join(args.results, "validation")
    os.makedirs(vdir, exist_ok=True)
    methods = METHODS.get(args.profile, METHODS["default"])
    for caps in ("flat", "round"):
        for spec, _ in SETS:
            print("make_self_collision_table: validate --self-collision %s %s (%s)" % (spec, caps, ", ".join(methods)),
                  file=sys.stderr, flush=True)
            subprocess.run([cdecom, "validate", "--self-collision", "--arm", ARM, "--set", spec, "--caps", caps,
                            "--methods", ",".join(methods), "--out-dir", vdir], check=True, stdout=subprocess.DEVNULL)
    raw_dir = os.path.join(args.results, "raw", args.profile)
    os.makedirs(raw_dir, exist_ok=True)
    raw = os.path.join(raw_dir, "self_collision.json")
    tmp = raw + ".tmp"
    print("make_self_collision_table: bench_exact (self queries)", file=sys.stderr, flush=True)
    load_before = results.load_average()
    subprocess.run([bench, "--benchmark_filter=BM_ArcArcKernel|BM_Self/", "--benchmark_repetitions=3",
                    "--benchmark_out=" + tmp, "--benchmark_out_format=json"], check=True, stdout=subprocess.DEVNULL)
    load_after = results.load_average()
    os.replace(tmp, raw)
    with open(raw) as f:
        medians = {b["run_name"]: b.get("median_us") for b in json.load(f)["benchmarks"]
                   if b.get("aggregate_name") == "median"}
    rows, method_rows = [], []
    for caps in ("flat", "round"):
        per = list(csv.DictReader(open(os.path.join(vdir, "validation-self-octarm-like-random10000-%s.csv" % caps))))
        pairs = {}
        for r in per:
            if r["exact_collision"] == "1":
                key = "%s-%s" % (r["section_a"], r["section_b"])
                pairs[key] = pairs.get(key, 0) + 1
        per_method = {tag: {r["method"]: r for r in csv.DictReader(open(os.path.join(
            vdir, "validation-self-octarm-like-%s-%s-summary.csv" % (tag, caps))))} for _, tag in SETS}
        summary = {tag: per_method[tag]["exact"] for _, tag in SETS}
        for m in methods:
            r = {tag: per_method[tag][m] for _, tag in SETS}
            method_rows.append([caps, m] + [int(r[t][k]) for _, t in SETS for k in ("false_positives", "false_negatives")]
                               + [sum(int(r[t]["conservative_flat"]) for _, t in SETS),
                                  fmt(float(r["random10000"]["median_us"]))])
        colliding = sum(pairs.values())
        rows.append([caps, len(per), colliding, fmt(100.0 * colliding / len(per)), pairs.get("1-2", 0),
                     pairs.get("2-3", 0), pairs.get("1-3", 0)]
                    + [int(summary[t]["false_positives"]) + int(summary[t]["false_negatives"]) for _, t in SETS]
                    + [int(summary[t]["unresolved"]) for _, t in SETS]
                    + [fmt(medians.get("BM_Self/collide_" + caps)), fmt(medians.get("BM_Self/distance_" + caps)),
                       fmt(medians.get("BM_ArcArcKernel"))])
    meta = results.provenance(args.build, extra={
        "source": "cdecom validate --self-collision (random:10000, near:2000 at 1e-3 and 1e-6, seed 2012) and "
                  "bench_exact BM_ArcArcKernel, BM_Self (3 repetitions)",
        "raw": os.path.relpath(raw, args.results), "profile": args.profile,
        "load_average_before": load_before, "load_average_after": load_after,
        "reference": "groundtruth/self_oracle.h (bisection over backbone pieces, certified brackets)",
        "rule": "README 'Self-collision': non-adjacent sections must not meet; adjacent ones exempt near the joint "
                "(round: within 2(w_i + w_i+1) of it on both sides; flat: the parts within a bend of pi)"})
    tables = os.path.join(args.results, "tables")
    os.makedirs(tables, exist_ok=True)
    results.write_table(os.path.join(tables, "self_collision"), COLUMNS, rows, meta,
                        "Self-collision of the default arm (exact self query against the self oracle): random "
                        "configurations that self-collide and the section pair of the closest colliding pair; "
                        "misclassified and unresolved configurations per set (unresolved flat-cap rows are contacts "
                        "at a flat end cap, where the exact query gives a conservative lower bound); median "
                        "single-shot times in microseconds (this machine; the sidecar records the load)")
    meta = dict(meta, source="cdecom validate --self-collision --methods %s (random:10000, near:2000 at 1e-3 and "
                "1e-6, seed 2012)" % ",".join(methods),
                timing="median over the random set of set_configuration + self_collide, one query at a time, "
                       "one method after another (validate_self.cpp)")
    results.write_table(os.path.join(tables, "self_collision_methods"), METHOD_COLUMNS, method_rows, meta,
                        "Self-collision per method against the self oracle (default arm): false alarms (fp) and "
                        "misses (fn) per set, the exact query's conservative flat-cap answers (at a cap disc; not "
                        "counted as misclassified), and the median time of one self query in microseconds. "
                        "Capsule chains: K capsules per section; fcl-mesh: N triangles per section, per-section "
                        "FCL models of the counted triangles built per query (surfaces only)")
    print(open(os.path.join(tables, "self_collision.md")).read())
    print(open(os.path.join(tables, "self_collision_methods.md")).read())


if __name__ == "__main__":
    try:
        main()
    except subprocess.CalledProcessError as e:
        print("make_self_collision_table: %s failed (exit %d)" % (" ".join(e.cmd[:3]), e.returncode), file=sys.stderr)
        sys.exit(1)
