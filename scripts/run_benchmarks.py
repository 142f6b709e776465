#!/usr/bin/python3
"""Runs bench_methods for one profile, split into independent shards, each written atomically to
RESULTS/raw/PROFILE/shard-I-of-N.json (Google Benchmark JSON). A shard whose file is already
complete, and made by the same bench_methods binary and datasets/configs files, is skipped, so an interrupted run restarts where it stopped; --fresh reruns everything.
Shards of one split can run on different machines: copy the shard files into one raw folder and
run make_tables.py (the merge, the only step that needs all shards). Usage:
    run_benchmarks.py --build BUILD [--profile default] [--shards N] [--shard I/N] [--results DIR] [--fresh]
Progress goes to stderr.
"""
import argparse
import glob
import json
import os
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "lib"))
import bench  # noqa: E402
import results  # noqa: E402


def tmp_prefix(i, n):
    return ".tmp-shard-%d-of-%d-" % (i, n)


def run_shard(binary, profile, i, n, out_path, fp):
    os.makedirs(os.path.dirname(out_path), exist_ok=True)
    # Named by its shard, so that a shard's own restart removes its leftovers and no other's.
    fd, tmp = tempfile.mkstemp(dir=os.path.dirname(out_path), prefix=tmp_prefix(i, n), suffix=".json")
    os.close(fd)
    try:
        # The shard's own context: where it ran, from which sources, and how loaded the machine was
        # (the shards run one after another, never beside validation or each other).
        rev, dirty = results.source_state()
        load_start = results.load_average()
        cmd = [binary, "--profile", profile, "--shard", "%d/%d" % (i, n), "--benchmark_out=" + tmp,
               "--benchmark_out_format=json", "--benchmark_context=fingerprint=" + fp,
               "--benchmark_context=cpu_model=" + results.cpu_model(),
               "--benchmark_context=git_revision=" + rev + ("-dirty" if dirty else ""),
               "--benchmark_context=git_dirty=" + ("true" if dirty else "false")]
        t0 = time.time()
        # The console table goes to stderr (progress); the JSON to the temporary file.
        proc = subprocess.run(cmd, stdout=sys.stderr, stderr=sys.stderr)
        if proc.returncode != 0:
            raise SystemExit("run_benchmarks: shard %d/%d failed (exit %d)" % (i, n, proc.returncode))
        if not bench.valid_shard(tmp, profile, fp):
            raise SystemExit("run_benchmarks: shard %d/%d wrote no valid JSON" % (i, n))
        with open(tmp) as f:
            data = json.load(f)
        data["context"]["load_average_start"] = load_start
        data["context"]["load_average_end"] = results.load_average()
        data["context"]["wall_seconds"] = round(time.time() - t0, 1)
        with open(tmp, "w") as f:
            json.dump(data, f, indent=1)
        os.replace(tmp, out_path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(results.ROOT, "build"))
    ap.add_argument("--profile", default="default", choices=["smoke", "default", "full"])
    ap.add_argument("--shards", type=int, default=None, help="split into N shards and run all of them")
    ap.add_argument("--shard", default=None, help="run only shard I/N")
    ap.add_argument("--results", default=os.path.join(results.ROOT, "results"))
    ap.add_argument("--fresh", action="store_true", help="rerun shards that are already complete")
    args = ap.parse_args()
    binary = bench.bench_binary(args.build, "bench_methods")
    if args.shard:
        i, n = (int(x) for x in args.shard.split("/"))
        if not 0 <= i < n:
            raise SystemExit("run_benchmarks: --shard needs 0 <= I < N")
        todo = [i]
    else:
        n = args.shards or {"smoke": 2, "default": 6, "full": 24}[args.profile]
        todo = list(range(n))
    # Shards of another split under the same profile would not merge: set them aside.
    for p in bench.shard_files(args.results, args.profile):
        if not p.endswith("-of-%d.json" % n):
            print("run_benchmarks: removing shard of another split: %s" % p, file=sys.stderr)
            try:
                os.remove(p)
            except FileNotFoundError:  # a task of the same split beside this one removed it first
                pass
    # Leftovers of interrupted runs of the shards this call runs only: other shards of the split may
    # be running right now beside it (Slurm array tasks, scripts/slurm/submit).
    for i in todo:
        for stale in glob.glob(os.path.join(bench.raw_dir(args.results, args.profile), tmp_prefix(i, n) + "*")):
            try:
                os.remove(stale)
            except FileNotFoundError:
                pass
    fp = bench.fingerprint(args.build)
    start = time.time()
    for i in todo:
        out = bench.shard_path(args.results, args.profile, i, n)
        if not args.fresh and bench.valid_shard(out, args.profile, fp):
            print("run_benchmarks: shard %d/%d already complete, skipped (%s)" % (i, n, os.path.relpath(out)),
                  file=sys.stderr)
            continue
        t0 = time.time()
        print("run_benchmarks: shard %d/%d (profile %s) ..." % (i, n, args.profile), file=sys.stderr)
        run_shard(binary, args.profile, i, n, out, fp)
        print("run_benchmarks: shard %d/%d done in %.0f s (%.0f s so far)" % (i, n, time.time() - t0, time.time() - start),
              file=sys.stderr)


if __name__ == "__main__":
    main()
