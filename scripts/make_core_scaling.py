#!/usr/bin/python3
"""results/tables/core_scaling.* and results/plots/core_scaling.{png,svg}: the exact core's cost
against the object's triangle count (the sphere scene's sphere at 100 to 10^5 triangles, 10^6 with
--profile full, and the 69k bunny) and against the number of sections (1 to 20, the arm's total
length kept), in callgrind instructions per single-shot query (core_counts: repeatable on a shared
machine), with the pairs reaching the kernel; and the fits that test the claim "logarithmic in
triangles, linear in sections" (least squares of instructions against log10 N and against S).
    make_core_scaling.py [--build BUILD] [--results DIR] [--profile smoke|default|full]
"""
import argparse
import json
import math
import os
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "lib"))
import results  # noqa: E402
import make_core_performance as perf  # noqa: E402

QUERIES = ["prepare", "collide", "distance"]
PROFILES = {
    "smoke": {"triangles": [100, 1000], "sections": [1, 3], "queries": 10, "bunny69k": False},
    "default": {"triangles": [100, 1000, 10000, 100000], "sections": [1, 2, 4, 8, 14, 20], "queries": 30,
                "bunny69k": True},
    "full": {"triangles": [100, 1000, 10000, 100000, 1000000], "sections": [1, 2, 3, 4, 5, 6, 8, 10, 12, 14, 16, 18, 20],
             "queries": 200, "bunny69k": True},
}


def fit(xs, ys):
    """Least-squares line y = a + b x and its R²."""
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    sxy = sum((x - mx) * (y - my) for x, y in zip(xs, ys))
    b = sxy / sxx if sxx > 0 else 0.0
    a = my - b * mx
    ss = sum((y - my) ** 2 for y in ys)
    r2 = 1 - sum((y - a - b * x) ** 2 for x, y in zip(xs, ys)) / ss if ss > 0 else 1.0
    return a, b, r2


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(results.ROOT, "build"))
    ap.add_argument("--results", default=os.path.join(results.ROOT, "results"))
    ap.add_argument("--profile", default="default", choices=sorted(PROFILES))
    args = ap.parse_args()
    t0 = time.time()
    p = PROFILES[args.profile]
    runs = []
    for n in p["triangles"]:
        runs += [("sphere-%d" % n, q, "flat", "bvh", p["queries"]) for q in QUERIES if q != "prepare"]
    if p["bunny69k"]:
        runs += [("bunny-69k", q, "flat", "bvh", p["queries"]) for q in ("collide", "distance")]
    for s in p["sections"]:
        runs += [("sections-%d" % s, q, "flat", "bvh", p["queries"]) for q in QUERIES]
    cg, note = perf.run_callgrind(args.build, runs)
    if cg is None:
        perf.die(note, "make_core_scaling")
    results.write_atomically(os.path.join(args.results, "raw", args.profile, "core_scaling.json"),
                             json.dumps(cg, indent=2) + "\n")
    columns = ["sweep", "object", "triangles", "sections", "query", "instructions_per_query", "kernel_pairs_per_query"]
    rows, series = [], {}
    for r in cg:
        scene = r["scene"]
        ir, pairs = r["instructions"] / r["queries"], r["kernel_calls"] / r["queries"]
        if scene.startswith("sphere-") or scene == "bunny-69k":
            tri = int(scene.split("-")[1]) if scene.startswith("sphere-") else 69666
            rows.append(["triangles", "sphere" if scene.startswith("sphere-") else "bunny-69k", tri, 3, r["query"],
                         "%d" % round(ir), "%.2f" % pairs])
            if scene.startswith("sphere-"):
                series.setdefault(("triangles", r["query"]), []).append((tri, ir))
        else:
            s = int(scene.split("-")[1])
            rows.append(["sections", "sphere", 2000, s, r["query"], "%d" % round(ir), "%.2f" % pairs])
            series.setdefault(("sections", r["query"]), []).append((s, ir))
    fits = {}
    for (sweep, q), pts in sorted(series.items()):
        xs = [math.log10(x) if sweep == "triangles" else x for x, _ in pts]
        a, b, r2 = fit(xs, [y for _, y in pts])
        fits["%s/%s" % (sweep, q)] = {"model": "a + b*log10(N)" if sweep == "triangles" else "a + b*S",
                                     "a": a, "b": b, "r2": r2}
        if sweep == "triangles":
            # The alternative: a power law, instructions ∝ N^b (b ≈ 0 logarithmic-like, 1 linear).
            a, b, r2 = fit([math.log10(x) for x, _ in pts], [math.log10(y) for _, y in pts])
            fits["%s/%s/power" % (sweep, q)] = {"model": "log10(I) = a + b*log10(N)", "a": a, "b": b, "r2": r2}
    stem = os.path.join(args.results, "tables", "core_scaling")
    meta = results.provenance(args.build, extra={"profile": args.profile, "queries_per_point": p["queries"],
                                                 "fits": fits, "callgrind_runs": cg})
    results.write_table(stem, columns, rows, meta,
                        "The exact core's cost against object triangles (sphere 100 to %d, the 69k bunny; 3-section "
                        "OctArm configurations) and against sections (1 to %d, same total length, 2,000-triangle "
                        "sphere): callgrind instructions and kernel pairs per single-shot query, flat caps, BVH; "
                        "fits in the sidecar" % (max(p["triangles"]), max(p["sections"])))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        from make_plots import save
        fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
        for q, style in (("collide", "o-"), ("distance", "s-"), ("prepare", "^-")):
            pts = series.get(("triangles", q))
            if pts:
                ax1.plot([x for x, _ in pts], [y for _, y in pts], style, label=q)
            pts = series.get(("sections", q))
            if pts:
                ax2.plot([x for x, _ in pts], [y for _, y in pts], style, label=q)
        for r in rows:
            if r[1] == "bunny-69k":
                ax1.plot([69666], [float(r[5])], "*", markersize=12, color="black" if r[4] == "collide" else "gray",
                         label="bunny-69k " + r[4])
        ax1.set_xscale("log")
        ax1.set_yscale("log")
        ax1.set_xlabel("object triangles (sphere)")
        ax1.set_ylabel("instructions per query (callgrind)")
        ax1.set_title("against triangles (log-log: the slope is the exponent)")
        ax2.set_xlabel("sections (same total length)")
        ax2.set_title("against sections")
        for ax in (ax1, ax2):
            ax.grid(alpha=0.3)
            ax.legend(fontsize=8)
        save(fig, os.path.join(args.results, "plots"), "core_scaling")
    except ImportError as e:
        print("make_core_scaling: no plot (%s)" % e, file=sys.stderr)
    for k, v in fits.items():
        print("make_core_scaling: %s: %s, a=%.4g b=%.4g R²=%.3f" % (k, v["model"], v["a"], v["b"], v["r2"]),
              file=sys.stderr)
    print("make_core_scaling: wrote %s.{csv,md,tex,meta.json} and plots/core_scaling in %.0f s" %
          (os.path.relpath(stem, results.ROOT), time.time() - t0), file=sys.stderr)


if __name__ == "__main__":
    main()
