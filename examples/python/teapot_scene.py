#!/usr/bin/env python3
"""The teapot scene from Python: 10,000 random configurations in one call, exact against a
tessellated baseline, and a picture of a colliding configuration (matplotlib, PNG).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/teapot_scene.py [--out PNG]

Needs the build (the module in build/python) and the datasets (scripts/fetch-datasets).
"""
import argparse
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]


class OneLineParser(argparse.ArgumentParser):
    def error(self, message):  # the project's rule: one line, exit status 2
        print(f"{self.prog}: error: {message}", file=sys.stderr)
        sys.exit(2)


def positive_int(text):
    v = int(text)
    if v <= 0:
        raise argparse.ArgumentTypeError(f"must be a positive integer (got {text})")
    return v


def main():
    p = OneLineParser(prog="teapot_scene.py", description=__doc__.splitlines()[0])
    p.add_argument("--scene", default=str(ROOT / "datasets" / "scenes" / "teapot.json"))
    p.add_argument("--count", type=positive_int, default=10000, help="random configurations checked in one call")
    p.add_argument("--compare", type=positive_int, default=200, help="configurations for the method comparison")
    p.add_argument("--baseline", default="fcl-mesh:2000:refit", help="a --method name to compare with exact")
    p.add_argument("--seed", type=int, default=2012)
    p.add_argument("--out", default=str(ROOT / "examples" / "python" / "teapot_scene.png"))
    args = p.parse_args()

    import cdecom

    try:
        scene = cdecom.Scene.from_json(args.scene)
        exact = cdecom.Exact(scene)  # flat caps, the paper's solid
        q = scene.arm.random(args.count, seed=args.seed)  # (count, 9): kappa, s, phi per section

        t0 = time.perf_counter()
        hits = exact.collide(q)  # one call, every core, the GIL released
        seconds = time.perf_counter() - t0
        print(f"exact: {len(q)} configurations in {seconds * 1e3:.1f} ms, {hits.sum()} collide "
              f"({hits.mean():.1%}) [noisy: wall time on a possibly shared machine]")

        # Two methods, one loop: the same calls for every method of the interface.
        sub = q[:args.compare]
        verdicts = {}
        for spec in ("exact", args.baseline):
            method = cdecom.make_method(spec, "flat", object=scene)
            t0 = time.perf_counter()
            verdicts[spec] = method.collide(sub)
            print(f"{spec:>22}: {len(sub)} configurations, {verdicts[spec].sum()} collide, "
                  f"{(time.perf_counter() - t0) / len(sub) * 1e6:.1f} us each (serial)")
        ref, base = verdicts["exact"], verdicts[args.baseline]
        print(f"{args.baseline} against exact: {np.sum(ref & ~base)} missed contacts, "
              f"{np.sum(~ref & base)} false alarms in {len(sub)}")

        # The first colliding configuration; when colliding, distance() reports one common point.
        k = int(np.flatnonzero(hits)[0])
        d = exact.distance(q[k])
        arm_mesh = cdecom.tessellate(q[k], 2000, scene.arm)
        draw(scene, q[k], arm_mesh, d, args.out)
        print(f"configuration {k + 1} collides (section {d.section + 1}); picture: {args.out}")
    except cdecom.InputError as e:
        print(f"teapot_scene.py: error: {e}", file=sys.stderr)
        return 2
    return 0


def draw(scene, q, arm_mesh, contact, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    import cdecom

    fig = plt.figure(figsize=(5, 5))
    ax = fig.add_subplot(projection="3d")
    ax.computed_zorder = False  # draw in call order, so the contact marker stays on top
    for mesh, face, edge, alpha in [(scene.mesh, "#c9b38a", "#8a7a5a", 0.35), (arm_mesh, "#5b8fd6", "none", 0.55)]:
        ax.add_collection3d(Poly3DCollection(mesh.vertices[mesh.triangles], facecolor=face, edgecolor=edge,
                                             linewidth=0.1, alpha=alpha))
    for section in cdecom.backbone(q, 50):
        ax.plot(*section.T, color="#1f3d7a", linewidth=1.5)
    ax.scatter(*contact.on_arm, color="#d62728", s=40, depthshade=False, zorder=10, label="contact point")
    pts = np.vstack([scene.mesh.vertices, arm_mesh.vertices])
    centre, half = (pts.max(0) + pts.min(0)) / 2, (pts.max(0) - pts.min(0)).max() / 2
    for set_lim, c in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), centre):
        set_lim(c - half, c + half)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")
    ax.tick_params(labelsize=7)
    ax.view_init(elev=18, azim=-60)
    ax.set_title("cdecom: a colliding configuration (exact, flat caps)", fontsize=9)
    ax.legend(loc="upper left", fontsize=8)
    # Written atomically: a temporary file beside the target, then renamed.
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(suffix=".png", dir=out.parent)
    os.close(fd)
    try:
        fig.savefig(tmp, dpi=90)
        os.chmod(tmp, 0o644)  # mkstemp makes it private
        os.replace(tmp, out)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)
    plt.close(fig)


if __name__ == "__main__":
    sys.exit(main())
