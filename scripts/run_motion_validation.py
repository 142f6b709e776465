#!/usr/bin/python3
"""The full-size validation of the certified motion test (issue 10's targets): bench_motion
--profile validation, one (scene, caps) unit at a time (teapot, bunny, plate, wire x flat, round:
10,000 random-short, 1,000 random-long, 1,000 thin and 100 grazing motions each), against the
motion ground truth (groundtruth/motion_oracle.h), with discrete:0.01 beside it. Each unit is
written atomically to RESULTS/raw/validation/motion/SCENE-CAPS.json with its own provenance
sidecar, and a unit already there is skipped, so an interrupted run resumes where it stopped.
Then RESULTS/tables/motion_validation.{csv,md,tex,meta.json} from the units present (missed
collisions and false alarms per scene, set, cap model and method; no times: a validation may
share the machine).

    run_motion_validation.py --build BUILD [--results RESULTS] [--units teapot/flat,...] [--threads T]
                             [--table-only] [--list] [--profile validation|smoke]
--list prints the units, one per line (scripts/slurm/submit's motion array runs one per task);
--profile smoke is bench_motion's smoke size (one unit, seconds: the Slurm tests), kept apart
under RESULTS/raw/validation/motion-smoke/.
"""
import argparse
import json
import os
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "lib"))
import results  # noqa: E402

SCENES = ["teapot", "bunny", "plate", "wire"]
CAPS = ["flat", "round"]
UNITS = ["%s/%s" % (s, c) for s in SCENES for c in CAPS]
# bench_motion's profile and its units for each size of this validation.
PROFILE_UNITS = {"validation": UNITS, "smoke": ["plate/flat"]}
COLUMNS = ["scene", "set", "caps", "method", "motions", "truth_collide", "truth_free", "truth_unresolved",
           "missed", "false_alarms", "false_alarms_near_contact"]


def unit_path(results_dir, unit, profile="validation"):
    folder = "motion" if profile == "validation" else "motion-" + profile
    return os.path.join(results_dir, "raw", "validation", folder, unit.replace("/", "-") + ".json")


def complete(path, profile="validation"):
    """The unit's rows and its sidecar (written after them) are there, from this profile."""
    try:
        with open(path) as f:
            data = json.load(f)
        return bool(data["rows"]) and data.get("profile") == profile and os.path.isfile(path[:-5] + ".meta.json")
    except (OSError, ValueError, KeyError):
        return False


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default="build")
    ap.add_argument("--results", default=os.path.join(results.ROOT, "results"))
    ap.add_argument("--units", help="comma-separated SCENE/CAPS (default: all of the profile's)")
    ap.add_argument("--threads", type=int, default=os.cpu_count() or 1, help="ground-truth threads (default: all cores)")
    ap.add_argument("--table-only", action="store_true", help="write the table from the units present")
    ap.add_argument("--list", action="store_true", help="print the profile's units, one per line, and stop")
    ap.add_argument("--profile", default="validation", choices=sorted(PROFILE_UNITS))
    args = ap.parse_args()
    known = PROFILE_UNITS[args.profile]
    if args.list:
        print("\n".join(known))
        return
    units = [u for u in (args.units or ",".join(known)).split(",") if u]
    for u in units:
        if u not in known:
            print("run_motion_validation: unknown unit '%s' (profile %s: %s)" % (u, args.profile, ", ".join(known)),
                  file=sys.stderr)
            sys.exit(2)
    bench = os.path.join(args.build, "bin", "bench_motion")
    if not args.table_only:
        if not os.path.exists(bench):
            print("run_motion_validation: %s not found (build first)" % bench, file=sys.stderr)
            sys.exit(2)
        for i, u in enumerate(units, 1):
            out = unit_path(args.results, u, args.profile)
            if complete(out, args.profile):
                print("run_motion_validation: [%d/%d] %s: complete, skipped" % (i, len(units), u), file=sys.stderr)
                continue
            os.makedirs(os.path.dirname(out), exist_ok=True)
            print("run_motion_validation: [%d/%d] %s ..." % (i, len(units), u), file=sys.stderr, flush=True)
            t0 = time.time()
            load_before = results.load_average()
            subprocess.run([bench, "--profile", args.profile, "--only", u, "--threads", str(args.threads), "--out", out],
                           check=True)
            meta = results.provenance(args.build, extra={
                "unit": u, "wall_seconds": round(time.time() - t0, 1), "truth_threads": args.threads,
                "load_average_before": load_before, "load_average_after": results.load_average()})
            results.write_atomically(out[:-5] + ".meta.json", json.dumps(meta, indent=2) + "\n")
    rows, done, provenance = [], [], {}
    for u in known:
        path = unit_path(args.results, u, args.profile)
        if not complete(path, args.profile):
            continue
        done.append(u)
        with open(path) as f:
            data = json.load(f)
        with open(path[:-5] + ".meta.json") as f:
            m = json.load(f)
        provenance[u] = {k: m.get(k) for k in ("git_revision", "git_dirty", "date", "wall_seconds", "truth_threads")}
        for r in data["rows"]:
            rows.append([r["scene"], r["set"], r["caps"], r["method"], r["motions"], r["truth_collide"], r["truth_free"],
                         r["truth_unresolved"], r["missed"], r["false_alarms"], r["false_alarms_near_contact"]])
    if not rows:
        print("run_motion_validation: no complete unit under %s" % os.path.dirname(unit_path(args.results, known[0], args.profile)),
              file=sys.stderr)
        sys.exit(1)
    certified_missed = sum(r[8] for r in rows if r[3] == "certified")
    certified_motions = sum(r[4] for r in rows if r[3] == "certified")
    meta = results.provenance(args.build, extra={
        "source": "bench_motion --profile validation --only SCENE/CAPS, one unit per file (scripts/run_motion_validation.py)",
        "bench_motion_profile": args.profile, "units_done": done, "units_missing": [u for u in known if u not in done],
        "units": provenance,
        "reference": "groundtruth/motion_oracle.h (CGAL oracle brackets at steps 1/64, motion bound between; "
                     "unresolved motions excluded from missed and false alarms)",
        "certified_motions": certified_motions, "certified_missed": certified_missed})
    tables = os.path.join(args.results, "tables")
    os.makedirs(tables, exist_ok=True)
    results.write_table(os.path.join(tables, "motion_validation"), COLUMNS, rows, meta,
                        "Full-size validation of the certified motion test against the motion ground truth "
                        "(%d of %d scene x cap-model units; certified: %d motions, %d missed), with "
                        "discrete:0.01 beside it" % (len(done), len(known), certified_motions, certified_missed))
    print(open(os.path.join(tables, "motion_validation.md")).read())


if __name__ == "__main__":
    try:
        main()
    except subprocess.CalledProcessError as e:
        print("run_motion_validation: %s failed (exit %d)" % (" ".join(e.cmd[:4]), e.returncode), file=sys.stderr)
        sys.exit(1)
