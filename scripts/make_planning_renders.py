#!/usr/bin/python3
"""Renders of planned paths (issue 12 item 6): for each planning scene, one `cdecom plan` query
(problem row 1 of the scene's first set, RRTConnect, seed 1, self-collision on) with exact + certified motions, and on
the thin scene also one with fcl-capsules:16 + ompl-discrete:0.05, whose path the certification
rejects. The arm is drawn at up to 8 states along the path (light to dark), the colliding state at
the witness τ of the first colliding edge in red. Writes RESULTS/plots/planning_render_*.{png,svg}.
    make_planning_renders.py [--build BUILD] [--results RESULTS]
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "lib"))
sys.path.insert(0, HERE)
import results  # noqa: E402
from make_plots import read_obj  # noqa: E402

CASES = [("shelf", "reach-low", "exact", "certified"), ("wall-hole", "through-hole", "exact", "certified"),
         ("thin", "across-plate", "exact", "certified"), ("clutter-mesh", "random", "exact", "certified"),
         ("thin", "across-plate", "fcl-capsules:16", "ompl-discrete:0.05")]


def plan(build, tmp, scene, kind, method, motion):
    prefix = os.path.join(results.ROOT, "datasets", "problems", scene + "." + kind)
    out = os.path.join(tmp, "path.csv")
    r = subprocess.run([os.path.join(build, "bin", "cdecom"), "plan", "--scene",
                        os.path.join(results.ROOT, "datasets", "scenes", scene + ".json"), "--start",
                        prefix + ".start.csv", "--goal", prefix + ".goal.csv", "--row", "1", "--planner", "RRTConnect",
                        "--method", method, "--motion", motion, "--time", "10", "--seed", "1", "--out", out,
                        "--self-collision"],
                       capture_output=True, text=True)
    if r.returncode != 0:
        return None, r.stdout.strip().splitlines()[-1] if r.stdout.strip() else r.stderr.strip()
    with open(out) as f:
        lines = [line.strip() for line in f if line.strip()]
    verdict = [line for line in r.stdout.splitlines() if line.startswith("certified:")][0]
    return lines, verdict


def render(build, plots, scene, kind, method, motion):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection
    with tempfile.TemporaryDirectory() as tmp:
        lines, verdict = plan(build, tmp, scene, kind, method, motion)
        if lines is None:
            print("make_planning_renders: %s %s: no path (%s)" % (scene, method, verdict), file=sys.stderr)
            return
        header, states = lines[0], [[float(x) for x in r.split(",")] for r in lines[1:]]
        pick = sorted({round(k * (len(states) - 1) / 7) for k in range(8)}) if len(states) > 8 else list(range(len(states)))
        rows = [states[k] for k in pick]
        m = re.search(r"first: edge (\d+), rows \d+-\d+, at tau ([0-9.eE+-]+)", verdict)
        if m:  # the colliding state q(τ) on the first colliding edge
            e, tau = int(m.group(1)) - 1, float(m.group(2))
            rows.append([a + tau * (b - a) for a, b in zip(states[e], states[e + 1])])
        configs = os.path.join(tmp, "draw.csv")
        with open(configs, "w") as f:
            f.write(header + "\n" + "".join(",".join("%.17g" % v for v in r) + "\n" for r in rows))
        arms = []
        for k in range(len(rows)):
            p = os.path.join(tmp, "s%d" % k)
            subprocess.run([os.path.join(build, "bin", "bench_tool"), "export-geometry", "--scene", scene,
                            "--configs", configs, "--row", str(k + 1), "--out-prefix", p, "--triangles", "300"],
                           check=True, stdout=subprocess.DEVNULL)
            arms.append(read_obj(p + "-arm.obj"))
        ov, og = read_obj(os.path.join(tmp, "s0-object.obj"))
        faces = og[None]
    fig = plt.figure(figsize=(12, 6))
    cmap = plt.get_cmap("Blues")
    for sub, (elev, azim, view) in enumerate(((20, -60, "perspective"), (89.9, -90, "top (x right, y up)"))):
        ax = fig.add_subplot(1, 2, sub + 1, projection="3d")
        ax.add_collection3d(Poly3DCollection(ov[faces], facecolor="0.7", edgecolor="0.5", lw=0.05, alpha=0.25))
        for k, (av, ag) in enumerate(arms):
            witness = m is not None and k == len(arms) - 1
            colour = "red" if witness else cmap(0.35 + 0.6 * k / max(1, len(pick) - 1))
            for f in ag.values():
                ax.add_collection3d(Poly3DCollection(av[f], facecolor=colour, edgecolor="none",
                                                     alpha=0.9 if witness else 0.45))
        pts = ov
        lo, hi = pts.min(axis=0), pts.max(axis=0)
        lo, hi = [min(lo[i], -0.6) for i in range(3)], [max(hi[i], 0.6) for i in range(3)]
        c = [(a + b) / 2 for a, b in zip(lo, hi)]
        r = max(b - a for a, b in zip(lo, hi)) / 2
        for i, setter in enumerate((ax.set_xlim, ax.set_ylim, ax.set_zlim)):
            setter(c[i] - r, c[i] + r)
        ax.set_box_aspect((1, 1, 1))
        ax.view_init(elev=elev, azim=azim)
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        ax.set_title(view, fontsize=9)
        if sub == 1:
            ax.set_zticks([])
    fig.suptitle("%s, problem %s:1, RRTConnect, %s @ %s (seed 1): %d states drawn of %d\n%s%s" % (
        scene, kind, method, motion, len(pick), len(states), verdict,
        " (red: the arm at the witness)" if m else ""), fontsize=10)
    stem = "planning_render_%s_%s" % (scene, method.replace(":", "-"))
    results.save_figure(fig, plots, stem)
    plt.close(fig)
    print("make_planning_renders: %s" % stem, file=sys.stderr)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default="build")
    ap.add_argument("--results", default="results")
    args = ap.parse_args()
    for case in CASES:
        render(args.build, os.path.join(args.results, "plots"), *case)


if __name__ == "__main__":
    main()
