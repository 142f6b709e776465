#!/usr/bin/env python3
"""The Python module's overhead against the C++ core, measured in one run (python/README.md).

    PYTHONPATH=build/python /usr/bin/python3 benchmarks/python_overhead.py [--out FILE.json]

1. Batch: Exact.collide over 100,000 seeded teapot configurations (one call, every core) against
   bench_exact's Batch100k/teapot/all_cores (collide_batch on the same configurations).
2. Single call: Exact.collide(q), one configuration per call, over bench_exact's 2,000 seeded
   configurations, against Exact/collide/teapot/flat/bvh/single_shot (the one-call collide).
The C++ side runs before and after the Python side, so drift of the machine shows. Release
binaries; on a shared machine every figure is noisy.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def cpp(bench, repetitions):
    out = subprocess.run(
        [str(bench), "--benchmark_filter=^(Batch100k/teapot/all_cores(/.*)?|Exact/collide/teapot/flat/bvh/single_shot)$",
         "--benchmark_format=json", f"--benchmark_repetitions={repetitions}", "--benchmark_min_time=0.5"],
        check=True, capture_output=True, text=True).stdout
    rows = [b for b in json.loads(out)["benchmarks"] if b.get("run_type") == "iteration"]
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
    batch = [b["real_time"] * scale[b["time_unit"]] for b in rows if b["name"].startswith("Batch100k")]
    batch_cpu = [b["cpu_time"] * scale[b["time_unit"]] for b in rows if b["name"].startswith("Batch100k")]  # all threads
    single = [b["real_time"] * scale[b["time_unit"]] * 1e6 for b in rows if b["name"].startswith("Exact/")]
    # CPU time of the one benchmark thread: less disturbed by other processes than wall time.
    single_cpu = [b["cpu_time"] * scale[b["time_unit"]] * 1e6 for b in rows if b["name"].startswith("Exact/")]
    return {"batch_s": batch, "batch_cpu_s": batch_cpu, "single_us": single, "single_cpu_us": single_cpu}


def python_side(repetitions):
    import numpy as np

    import cdecom
    scene = cdecom.Scene.from_json(str(ROOT / "datasets" / "scenes" / "teapot.json"))
    exact = cdecom.Exact(scene)
    q = scene.arm.random(100000, seed=2012)
    exact.collide(q[:1000])  # warm up threads and pages
    batch, batch_cpu = [], []
    for _ in range(repetitions):
        t0, c0 = time.perf_counter(), time.process_time()  # process_time: every thread
        hits = exact.collide(q)
        batch.append(time.perf_counter() - t0)
        batch_cpu.append(time.process_time() - c0)
    rows = list(scene.arm.random(2000, seed=2012))  # bench_exact's fixture set
    single, single_cpu = [], []
    for _ in range(repetitions):
        t0, c0 = time.perf_counter(), time.thread_time()
        for _ in range(5):
            for r in rows:
                exact.collide(r)
        single.append((time.perf_counter() - t0) / (5 * len(rows)) * 1e6)
        single_cpu.append((time.thread_time() - c0) / (5 * len(rows)) * 1e6)
    return {"batch_s": batch, "batch_cpu_s": batch_cpu, "single_us": single, "single_cpu_us": single_cpu, "colliding": float(np.mean(hits))}


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--bench", default=str(ROOT / "build" / "bin" / "bench_exact"))
    p.add_argument("--repetitions", type=int, default=5)
    p.add_argument("--out", help="write the figures as JSON (atomically)")
    args = p.parse_args()
    if not Path(args.bench).exists():
        print(f"python_overhead.py: error: {args.bench}: no such binary (build bench_exact)", file=sys.stderr)
        return 2
    print("C++ (before) ...", file=sys.stderr)
    before = cpp(args.bench, args.repetitions)
    print("Python ...", file=sys.stderr)
    py = python_side(args.repetitions)
    print("C++ (after) ...", file=sys.stderr)
    after = cpp(args.bench, args.repetitions)
    med = statistics.median
    cpp_batch = med(before["batch_s"] + after["batch_s"])
    cpp_single = med(before["single_us"] + after["single_us"])
    result = {
        "note": "noisy, machine shared; medians over repetitions; C++ = bench_exact (Release)",
        "load_average": os.getloadavg(),
        "batch_100k": {"python_s": med(py["batch_s"]), "cpp_s": cpp_batch,
                       "cpp_before_s": med(before["batch_s"]), "cpp_after_s": med(after["batch_s"]),
                       "python_configs_per_s": 100000 / med(py["batch_s"]), "cpp_configs_per_s": 100000 / cpp_batch,
                       "ratio_python_over_cpp": med(py["batch_s"]) / cpp_batch,
                       "python_cpu_s": med(py["batch_cpu_s"]),
                       "cpp_cpu_s": med(before["batch_cpu_s"] + after["batch_cpu_s"]),
                       "cpu_ratio_python_over_cpp": med(py["batch_cpu_s"]) / med(before["batch_cpu_s"] + after["batch_cpu_s"])},
        "single_collide": {"python_us": med(py["single_us"]), "cpp_us": cpp_single,
                           "cpp_before_us": med(before["single_us"]), "cpp_after_us": med(after["single_us"]),
                           "overhead_us": med(py["single_us"]) - cpp_single,
                           "python_cpu_us": med(py["single_cpu_us"]),
                           "cpp_cpu_us": med(before["single_cpu_us"] + after["single_cpu_us"]),
                           "overhead_cpu_us": med(py["single_cpu_us"]) - med(before["single_cpu_us"] + after["single_cpu_us"])},
        "raw": {"cpp_before": before, "python": py, "cpp_after": after},
    }
    b, s = result["batch_100k"], result["single_collide"]
    print(f"batch, 100,000 teapot configurations: Python {b['python_s'] * 1e3:.1f} ms, C++ {b['cpp_s'] * 1e3:.1f} ms "
          f"(before {b['cpp_before_s'] * 1e3:.1f}, after {b['cpp_after_s'] * 1e3:.1f}); ratio {b['ratio_python_over_cpp']:.3f}")
    print(f"batch, process CPU time (all threads): Python {b['python_cpu_s']:.3f} s, C++ {b['cpp_cpu_s']:.3f} s; "
          f"ratio {b['cpu_ratio_python_over_cpp']:.3f}")
    print(f"single collide(q): Python {s['python_us']:.3f} us, C++ {s['cpp_us']:.3f} us "
          f"(before {s['cpp_before_us']:.3f}, after {s['cpp_after_us']:.3f}); overhead {s['overhead_us']:.3f} us")
    print(f"single collide(q), thread CPU time: Python {s['python_cpu_us']:.3f} us, C++ {s['cpp_cpu_us']:.3f} us; "
          f"overhead {s['overhead_cpu_us']:.3f} us")
    print(f"load average {result['load_average'][0]:.2f}: noisy, machine shared")
    if args.out:
        out = Path(args.out)
        fd, tmp = tempfile.mkstemp(dir=out.parent or ".", suffix=".json")
        with os.fdopen(fd, "w") as f:
            json.dump(result, f, indent=2)
        os.replace(tmp, out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
