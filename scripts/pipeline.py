#!/usr/bin/python3
"""The benchmark pipeline of one profile: run the shards (skipping complete ones), merge them into
the tables, draw the plots. `scripts/reproduce` calls it with the default profile (--full: full).
    pipeline.py [--profile default|full|smoke] [--build BUILD] [--results DIR] [--shards N] [--fresh]
    pipeline.py --shard I/N ...     run one shard only (no merge: the merge needs every shard)
    pipeline.py --merge-only ...    merge shards already present (e.g. copied from other machines)
"""
import argparse
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "lib"))
import results  # noqa: E402


def step(msg):
    print("\n== pipeline: %s" % msg, file=sys.stderr, flush=True)


def run(script, *args):
    subprocess.run(["/usr/bin/python3", os.path.join(HERE, script), *args], check=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--profile", default="default", choices=["smoke", "default", "full"])
    ap.add_argument("--build", default=os.path.join(results.ROOT, "build"))
    ap.add_argument("--results", default=os.path.join(results.ROOT, "results"))
    ap.add_argument("--shards", type=int)
    ap.add_argument("--shard")
    ap.add_argument("--fresh", action="store_true")
    ap.add_argument("--merge-only", action="store_true")
    ap.add_argument("--skip-renders", action="store_true")
    args = ap.parse_args()
    common = ["--build", args.build, "--profile", args.profile, "--results", args.results]
    t0 = time.time()
    if not args.merge_only:
        step("benchmarks (profile %s)" % args.profile)
        extra = (["--shard", args.shard] if args.shard else []) + (["--shards", str(args.shards)] if args.shards else [])
        run("run_benchmarks.py", *common, *extra, *(["--fresh"] if args.fresh else []))
        if args.shard:
            step("shard %s done; merge with --merge-only once every shard is present" % args.shard)
            return
    step("tables (merge)")
    run("make_tables.py", *common)
    step("plots")
    run("make_plots.py", "--build", args.build, "--results", args.results,
        *(["--skip-renders"] if args.skip_renders else []))
    step("done in %.0f s" % (time.time() - t0))


if __name__ == "__main__":
    main()
