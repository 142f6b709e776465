"""Shared by the harness scripts: where shards live, how to read and merge them, the paper's
published numbers, and the list of every table/plot (with its columns) a run must produce."""
import glob
import json
import os
import re

import results

# The paper's published figures (Li & Xiao, "CD-ECoM", ICRA 2012), measured on their 2.4 GHz machine.
# mesh1 = 2,000 and mesh2 = 8,000 triangles per section; their mesh baseline is OPCODE.
PAPER_MACHINE = "paper, 2.4 GHz (theirs)"
PAPER_TABLE1 = {  # model -> (space bytes, build ms or None)
    "exact": (36, None),
    "mesh1": (18000, 50.0),
    "mesh2": (72000, 193.0),
}
PAPER_TABLE2 = {"CD-ECoM": [42, 8, 12], "OPCODE mesh1": [17, 10, 15], "OPCODE mesh2": [47, 21, 38]}
PAPER_TABLE3 = {"CD-ECoM": [107, 6, 15], "OPCODE mesh1": [58, 60, 69], "OPCODE mesh2": [98, 105, 127]}
PAPER_TABLE4 = {"CD-ECoM": 7.69, "OPCODE mesh1": 8.62, "OPCODE mesh2": 30.63}
# Which of our methods stands beside which published row.
PAPER_ROW_FOR = {"paper": "CD-ECoM", "exact": "CD-ECoM", "ode-opcode:2000": "OPCODE mesh1",
                 "ode-opcode:8000": "OPCODE mesh2"}
PAPER_MODEL_FOR = {"exact": "exact", "paper": "exact", "ode-opcode:2000": "mesh1", "ode-opcode:8000": "mesh2",
                   "fcl-mesh:2000": "mesh1", "fcl-mesh:8000": "mesh2", "bullet-gimpact:2000": "mesh1",
                   "bullet-gimpact:8000": "mesh2", "cgal-points:2000": "mesh1", "cgal-points:8000": "mesh2"}

# Every table stem with the columns it must have (the smoke test checks these).
TABLES = {
    "table1_space_time": ["model", "description", "space_bytes", "build_ms_median", "build_ms_p25", "build_ms_p75",
                          "rebuild_per_configuration", "paper_space_bytes", "paper_build_ms"],
    "table2_teapot": ["method", "config", "collision", "single_shot_ms", "single_shot_ms_p25", "single_shot_ms_p75",
                      "build_ms", "query_only_ms", "warm_ms", "paper_algorithm", "paper_ms"],
    "table3_bunny": ["method", "config", "collision", "single_shot_ms", "single_shot_ms_p25", "single_shot_ms_p75",
                     "build_ms", "query_only_ms", "warm_ms", "paper_algorithm", "paper_ms"],
    "table4_random100": ["method", "configs", "collisions", "single_shot_ms_mean", "single_shot_ms_median",
                         "single_shot_ms_p25", "single_shot_ms_p75", "build_ms_median", "query_only_ms_median",
                         "warm_ms_median", "paper_algorithm", "paper_mean_ms"],
    "accuracy_vs_resolution": ["scene", "caps", "method", "family", "resolution", "configs", "near_configs",
                               "false_positives", "false_negatives", "fp_rate", "fn_rate", "near_misclassified",
                               "dist_err_median_mm", "dist_err_p95_mm", "dist_err_max_mm", "single_shot_ms",
                               "single_shot_ms_p25", "single_shot_ms_p75", "build_ms", "query_only_ms", "warm_ms",
                               "distance_single_shot_ms", "model_bytes"],
    "object_scaling": ["object", "triangles", "closed", "object_bytes", "prepare_ms", "collide_single_shot_us",
                       "collide_single_shot_us_p25", "collide_single_shot_us_p75", "collide_query_only_us",
                       "collide_warm_us", "distance_single_shot_us", "collisions", "configs"],
    "headline_ratios": ["ratio", "numerator", "denominator", "value", "numerator_ms", "denominator_ms", "basis"],
    "headline_comparison": ["method", "family", "resolution", "bv", "mode", "single_shot_ms", "single_shot_ms_p25",
                            "single_shot_ms_p75", "build_ms", "query_only_ms", "ratio_to_exact", "alone_single_shot_ms",
                            "alone_ratio_to_exact", "collisions",
                            "verdicts_differ", "sweep_misclassified", "best"],
    "tessellation_cost": ["resolution", "arm_triangles", "arm_vertices", "new_ms", "new_ms_p25", "new_ms_p75",
                          "move_ms", "move_ms_p25", "move_ms_p75"],
}
PLOTS = ["time_vs_resolution", "error_vs_resolution", "accuracy_time_tradeoff", "table2_bars", "table3_bars",
         "object_scaling"] + ["render_config%d" % k for k in range(1, 7)]


def raw_dir(results_dir, profile):
    return os.path.join(results_dir, "raw", profile)


def shard_path(results_dir, profile, i, n):
    return os.path.join(raw_dir(results_dir, profile), "shard-%d-of-%d.json" % (i, n))


def valid_shard(path, profile, fingerprint=None):
    """A finished shard: parseable JSON from bench_methods with the right profile (and, when given,
    made by the same binary and configuration files: a rebuilt harness reruns its shards)."""
    try:
        with open(path) as f:
            data = json.load(f)
    except (OSError, ValueError):
        return False
    ctx = data.get("context", {})
    if fingerprint is not None and ctx.get("fingerprint") != fingerprint:
        return False
    return ctx.get("profile") == profile and isinstance(data.get("benchmarks"), list)


def fingerprint(build_dir):
    """What a shard's numbers depend on: the bench_methods binary and the versioned inputs."""
    paths = [bench_binary(build_dir, "bench_methods")]
    paths += sorted(glob.glob(os.path.join(results.ROOT, "datasets", "configs", "*.csv")))
    paths += sorted(glob.glob(os.path.join(results.ROOT, "datasets", "scenes", "*.json")))
    return results.sha256_of_files(paths)[:16]


_ITER = re.compile(r"/iterations:\d+.*$")


def load_points(results_dir, profile, expected_names=None):
    """Merges every shard of one split (shard-*-of-N.json) into {point name: counters}. Raises if a
    shard of the split is missing, a point appears twice, or an expected point is absent."""
    paths = sorted(glob.glob(os.path.join(raw_dir(results_dir, profile), "shard-*-of-*.json")))
    if not paths:
        raise SystemExit("merge: no shards under %s (run scripts/run_benchmarks.py first)" % raw_dir(results_dir, profile))
    splits = {int(re.search(r"-of-(\d+)\.json$", p).group(1)) for p in paths}
    if len(splits) != 1:
        raise SystemExit("merge: shards of different splits %s under %s; remove the stale ones" %
                         (sorted(splits), raw_dir(results_dir, profile)))
    n = splits.pop()
    points, contexts = {}, []
    for i in range(n):
        p = shard_path(results_dir, profile, i, n)
        if not valid_shard(p, profile):
            raise SystemExit("merge: shard %d/%d missing or incomplete: %s" % (i, n, p))
        with open(p) as f:
            data = json.load(f)
        contexts.append(data["context"])
        for b in data["benchmarks"]:
            name = _ITER.sub("", b["name"])
            if name in points:
                raise SystemExit("merge: %s appears in two shards" % name)
            points[name] = b
    if expected_names is not None:
        missing = [x for x in expected_names if x not in points]
        if missing:
            raise SystemExit("merge: %d points missing, e.g. %s" % (len(missing), missing[0]))
    return points, contexts, n


def shard_files(results_dir, profile):
    return sorted(glob.glob(os.path.join(raw_dir(results_dir, profile), "shard-*-of-*.json")))


def bench_binary(build_dir, name):
    return os.path.join(build_dir, "bin", name)


def root():
    return results.ROOT
