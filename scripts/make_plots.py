#!/usr/bin/python3
"""Plots under RESULTS/plots (PNG and SVG) from the tables make_tables.py wrote, and the renders of
the six paper configurations (geometry exported by bench_tool export-geometry). Usage:
    make_plots.py --build BUILD [--results RESULTS] [--skip-renders]
"""
import argparse
import io
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "lib"))
import bench  # noqa: E402
import results  # noqa: E402

FAMILY_STYLE = {
    "fcl-mesh": ("tab:blue", "o"), "bullet-gimpact": ("tab:orange", "s"), "ode-opcode": ("tab:green", "^"),
    "cgal-points": ("tab:purple", "D"), "fcl-capsules": ("tab:brown", "v"), "exact": ("black", "*"),
    "fcl-octree": ("tab:olive", "h"),
    "paper": ("tab:red", "P"), "exact-nobvh": ("tab:gray", "X"),
}
SECTION_COLOURS = ["#1f77b4", "#2ca02c", "#ff7f0e"]


def save(fig, plots, stem):
    """PNG and SVG, each atomically (rendered to memory, then written)."""
    for ext in ("png", "svg"):
        buf = io.BytesIO() if ext == "png" else io.StringIO()
        fig.savefig(buf, format=ext, dpi=130 if ext == "png" else None, bbox_inches="tight")
        path = os.path.join(plots, stem + "." + ext)
        os.makedirs(plots, exist_ok=True)
        fd, tmp = tempfile.mkstemp(dir=plots, prefix=".tmp-")
        with os.fdopen(fd, "wb" if ext == "png" else "w") as f:
            f.write(buf.getvalue())
        os.replace(tmp, path)
    plt.close(fig)


def read(tables, stem):
    return pd.read_csv(os.path.join(tables, stem + ".csv"))


def plot_resolution(acc_all, plots):
    acc = acc_all[acc_all.caps == "flat"]
    rnd = acc_all[acc_all.caps == "round"]
    scenes = sorted(acc.scene.unique())
    fig, axes = plt.subplots(len(scenes), 3, figsize=(18, 4.4 * len(scenes)), squeeze=False)
    for r, scene in enumerate(scenes):
        a = acc[acc.scene == scene]
        ex = a[a.family == "exact"].iloc[0]
        for col, fams, xlabel in ((0, ["fcl-mesh", "bullet-gimpact", "ode-opcode", "cgal-points"],
                                   "N (triangles or points per section)"),
                                  (1, ["fcl-capsules"], "K (capsules per section)"),
                                  (2, ["fcl-octree"], "R (voxel edge, mm; finer to the right), 16 capsules per section")):
            ax = axes[r][col]
            for fam in fams:
                d = a[a.family == fam].sort_values("resolution")
                if d.empty:
                    continue
                colour, marker = FAMILY_STYLE[fam]
                yerr = np.vstack([d.single_shot_ms - d.single_shot_ms_p25, d.single_shot_ms_p75 - d.single_shot_ms])
                ax.errorbar(d.resolution, d.single_shot_ms, yerr=yerr, color=colour, marker=marker, capsize=3,
                            label=fam + " single-shot (build + first query)")
                ax.plot(d.resolution, d.query_only_ms, color=colour, ls="--", lw=1, label=fam + " first query only")
            ax.axhline(ex.single_shot_ms, color="black", lw=1.5, label="exact single-shot (%.3g ms)" % ex.single_shot_ms)
            ax.set_xscale("log", base=2)
            if col == 2:
                ax.invert_xaxis()
            ax.set_yscale("log")
            ax.set_xlabel(xlabel)
            ax.set_ylabel("time per configuration (ms), median [p25, p75]")
            ax.set_title("%s: collide time vs arm resolution" % scene)
            ax.grid(True, which="both", alpha=0.3)
            ax.legend(fontsize=7)
    save(fig, plots, "time_vs_resolution")

    fig, axes = plt.subplots(len(scenes), 3, figsize=(18, 4.4 * len(scenes)), squeeze=False)
    for r, scene in enumerate(scenes):
        a = acc[acc.scene == scene]
        ax = axes[r][2]
        for solid, frame, ls in (("flat", a, "-"), ("round", rnd[rnd.scene == scene], ":")):
            d = frame[frame.family == "fcl-octree"].sort_values("resolution")
            if d.empty:
                continue
            ax.plot(d.resolution, 100.0 * (d.false_positives + d.false_negatives) / d.configs, color="tab:olive",
                    marker="h", ls=ls, label="misclassified (%%) vs %s-cap solid" % solid)
            dm = d[d.dist_err_max_mm.notna()]
            ax.plot(dm.resolution, dm.dist_err_max_mm, color="tab:gray", marker="h", ls=ls,
                    label="max distance error (mm) vs %s-cap solid" % solid)
        ax.set_xscale("log", base=2)
        ax.set_yscale("symlog", linthresh=0.1)
        ax.invert_xaxis()
        ax.set_xlabel("R (voxel edge, mm; finer to the right), 16 capsules per section")
        ax.set_title("%s: fcl-octree error vs voxel size" % scene)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
        ax = axes[r][0]
        for fam in ["fcl-mesh", "bullet-gimpact", "ode-opcode", "cgal-points", "fcl-capsules"]:
            d = a[a.family == fam].sort_values("resolution")
            if d.empty:
                continue
            colour, marker = FAMILY_STYLE[fam]
            wrong = 100.0 * (d.false_positives + d.false_negatives) / d.configs
            ax.plot(d.resolution, wrong, color=colour, marker=marker, label=fam)
        d = rnd[(rnd.scene == scene) & (rnd.family == "fcl-capsules")].sort_values("resolution")
        if not d.empty:
            ax.plot(d.resolution, 100.0 * (d.false_positives + d.false_negatives) / d.configs, color="tab:brown",
                    marker="v", ls=":", label="fcl-capsules vs round-cap solid")
        ax.set_xscale("log", base=2)
        ax.set_xlabel("resolution (N per section; K for fcl-capsules)")
        ax.set_ylabel("misclassified configurations (%)")
        ax.set_title("%s: wrong verdicts vs reference (oracle); exact: %d" % (
            scene, int((a[a.family == "exact"].false_positives + a[a.family == "exact"].false_negatives).iloc[0])))
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
        ax = axes[r][1]
        for fam in ["fcl-mesh", "cgal-points", "fcl-capsules"]:
            d = a[(a.family == fam) & a.dist_err_max_mm.notna()].sort_values("resolution")
            if d.empty:
                continue
            colour, marker = FAMILY_STYLE[fam]
            ax.plot(d.resolution, d.dist_err_max_mm, color=colour, marker=marker, label=fam + " max")
            ax.plot(d.resolution, d.dist_err_median_mm, color=colour, marker=marker, ls="--", label=fam + " median")
        d = rnd[(rnd.scene == scene) & (rnd.family == "fcl-capsules")].sort_values("resolution")
        if not d.empty:
            ax.plot(d.resolution, d.dist_err_max_mm, color="tab:brown", marker="v", ls=":",
                    label="fcl-capsules max, vs round-cap solid")
        ax.set_xscale("log", base=2)
        ax.set_yscale("log")
        ax.set_xlabel("resolution (N per section; K for fcl-capsules)")
        ax.set_ylabel("|distance - exact distance| (mm), free configurations")
        ax.set_title("%s: distance error vs resolution (exact: 0)" % scene)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    save(fig, plots, "error_vs_resolution")

    fig, axes = plt.subplots(1, len(scenes), figsize=(7 * len(scenes), 5), squeeze=False)
    for r, scene in enumerate(scenes):
        a = acc[acc.scene == scene]
        ax = axes[0][r]
        for fam in ["fcl-mesh", "bullet-gimpact", "ode-opcode", "cgal-points", "fcl-capsules", "fcl-octree", "paper",
                    "exact"]:
            d = a[a.family == fam].sort_values("resolution")
            if d.empty:
                continue
            colour, marker = FAMILY_STYLE[fam]
            wrong = 100.0 * (d.false_positives + d.false_negatives) / d.configs
            ax.plot(d.single_shot_ms, wrong, color=colour, marker=marker, ms=12 if fam == "exact" else 6,
                    ls="-" if len(d) > 1 else "none", label=fam)
            for _, row in d.iterrows():
                if row.resolution:
                    ax.annotate(str(int(row.resolution)), (row.single_shot_ms, 100.0 * (row.false_positives +
                                row.false_negatives) / row.configs), fontsize=6, xytext=(3, 3), textcoords="offset points")
        ax.set_xscale("log")
        ax.set_xlabel("single-shot time per configuration (ms, median)")
        ax.set_ylabel("misclassified configurations (%)")
        ax.set_title("%s: accuracy vs time (labels: N, K, or R mm for fcl-octree)" % scene)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    save(fig, plots, "accuracy_time_tradeoff")


def plot_bars(df, paper, stem, plots, title, first):
    methods = list(dict.fromkeys(df.method))
    fig, (ax, axp) = plt.subplots(1, 2, figsize=(14, 5), gridspec_kw={"width_ratios": [3, 1]})
    width = 0.8 / len(methods)
    x = np.arange(3)
    cmap = plt.get_cmap("tab20")
    for j, m in enumerate(methods):
        d = df[df.method == m].sort_values("config")
        err = np.vstack([d.single_shot_ms - d.single_shot_ms_p25, d.single_shot_ms_p75 - d.single_shot_ms])
        ax.bar(x + (j - len(methods) / 2 + 0.5) * width, d.single_shot_ms, width, yerr=err, capsize=2,
               color=cmap(j % 20), label=m)
    ax.set_yscale("log")
    ax.set_xticks(x)
    labels = ["config %d\n(%s)" % (first + k, ["free", "section 3", "section 2"][k]) for k in range(3)]
    ax.set_xticklabels(labels)
    ax.set_ylabel("single-shot time (ms), median [p25, p75]")
    ax.set_title(title + " - ours, this machine")
    ax.legend(fontsize=7, ncol=6, loc="upper center", bbox_to_anchor=(0.5, -0.14))
    ax.grid(True, axis="y", which="both", alpha=0.3)
    width = 0.8 / len(paper)
    for j, (name, vals) in enumerate(paper.items()):
        axp.bar(x + (j - len(paper) / 2 + 0.5) * width, vals, width, label=name, hatch="//", alpha=0.7)
    axp.set_xticks(x)
    axp.set_xticklabels(["config %d" % (first + k) for k in range(3)])
    axp.set_ylabel("ms")
    axp.set_title("published (theirs, 2.4 GHz)")
    axp.legend(fontsize=7)
    save(fig, plots, stem)


def plot_objects(obj, plots):
    fig, ax = plt.subplots(figsize=(7, 5))
    sph = obj[obj.object.str.startswith("sphere")].sort_values("triangles")
    for col, label, colour in (("collide_single_shot_us", "collide single-shot", "black"),
                               ("distance_single_shot_us", "distance single-shot", "tab:blue"),
                               ("collide_warm_us", "collide warm", "tab:gray")):
        ax.plot(sph.triangles, sph[col], marker="o", color=colour, label="spheres: " + label)
        dec = obj[obj.object.str.startswith("bunny-69k")].sort_values("triangles")
        ax.plot(dec.triangles, dec[col], marker="*", ms=10, ls="--", color=colour,
                label="69k bunny and its CGAL decimations: " + label)
        bun = obj[obj.object == "bunny-3851"]
        ax.scatter(bun.triangles, bun[col], marker="s", s=60, color=colour, label="3,851-triangle bunny: " + label)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("object triangles")
    ax.set_ylabel("time per configuration (us, median)")
    ax.set_title("exact method vs object resolution")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    save(fig, plots, "object_scaling")


def read_obj(path):
    verts, groups, cur = [], {}, None
    with open(path) as f:
        for line in f:
            p = line.split()
            if not p:
                continue
            if p[0] == "v":
                verts.append([float(t) for t in p[1:4]])
            elif p[0] == "g":
                cur = p[1]
            elif p[0] == "f":
                groups.setdefault(cur, []).append([int(t) - 1 for t in p[1:4]])
    return np.array(verts), {g: np.array(f) for g, f in groups.items()}


def renders(build, plots):
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection
    tool = bench.bench_binary(build, "bench_tool")
    cases = [("teapot", "paper_table2_teapot.csv", k) for k in (1, 2, 3)]
    cases += [("bunny", "paper_table3_bunny.csv", k) for k in (1, 2, 3)]
    kinds = ["no collision", "collision with section 3", "collision with section 2"]
    with tempfile.TemporaryDirectory() as tmp:
        for idx, (scene, file, row) in enumerate(cases, start=1):
            prefix = os.path.join(tmp, "config%d" % idx)
            subprocess.run([tool, "export-geometry", "--scene", scene, "--configs",
                            os.path.join(results.ROOT, "datasets", "configs", file), "--row", str(row),
                            "--out-prefix", prefix, "--triangles", "600"], check=True)
            av, ag = read_obj(prefix + "-arm.obj")
            ov, og = read_obj(prefix + "-object.obj")
            faces = og[None]
            contacts = pd.read_csv(prefix + "-contacts.csv")
            summary = pd.read_csv(prefix + "-summary.csv").iloc[0]
            hit = set(contacts.triangle)
            fig = plt.figure(figsize=(13, 6.5))
            grey = [t for t in range(len(faces)) if t not in hit]
            for sub, (elev, azim, view) in enumerate(((18, -60, "perspective"), (89.9, -90, "top (x right, y up)"))):
                ax = fig.add_subplot(1, 2, sub + 1, projection="3d")
                ax.add_collection3d(Poly3DCollection(ov[faces[grey]], facecolor="0.75", edgecolor="0.55", lw=0.1,
                                                     alpha=0.35))
                if hit:
                    ax.add_collection3d(Poly3DCollection(ov[faces[sorted(hit)]], facecolor="red", edgecolor="darkred",
                                                         lw=0.3, alpha=1.0))
                for s_idx, (g, f) in enumerate(sorted(ag.items())):
                    ax.add_collection3d(Poly3DCollection(av[f], facecolor=SECTION_COLOURS[s_idx % 3], edgecolor="none",
                                                         alpha=0.55))
                if hit:
                    # matplotlib does not depth-sort across collections: mark the contact region on top.
                    cent = ov[faces[sorted(hit)]].mean(axis=1)
                    ax.scatter(cent[:, 0], cent[:, 1], cent[:, 2], color="red", s=18, depthshade=False, zorder=10)
                pts = np.vstack([av, ov])
                lo, hi = pts.min(axis=0), pts.max(axis=0)
                c, r = (lo + hi) / 2, (hi - lo).max() / 2
                ax.set_xlim(c[0] - r, c[0] + r)
                ax.set_ylim(c[1] - r, c[1] + r)
                ax.set_zlim(c[2] - r, c[2] + r)
                ax.set_box_aspect((1, 1, 1))
                ax.view_init(elev=elev, azim=azim)
                ax.set_xlabel("x (m)")
                ax.set_ylabel("y (m)")
                ax.set_zlabel("z (m)")
                ax.set_title(view, fontsize=9)
                if sub == 1:
                    ax.set_zticks([])
                    ax.set_zlabel("")
                if sub == 0:
                    handles = [plt.Rectangle((0, 0), 1, 1, color=SECTION_COLOURS[k]) for k in range(3)]
                    handles += [plt.Rectangle((0, 0), 1, 1, color="0.75"), plt.Rectangle((0, 0), 1, 1, color="red")]
                    ax.legend(handles, ["section 1", "section 2", "section 3", scene, "colliding triangles"],
                              fontsize=8, loc="upper left")
            sections = sorted(set(contacts.section))
            fig.suptitle("Configuration %d (%s): %s\nexact: %s; object triangles hit: %d%s" % (
                idx, scene, kinds[(idx - 1) % 3],
                "collision" if summary.collision else "free, distance %.1f mm" % (1000 * summary.distance),
                len(hit), (" (section %s)" % ",".join(str(k) for k in sections)) if sections else ""), fontsize=11)
            save(fig, plots, "render_config%d" % idx)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(results.ROOT, "build"))
    ap.add_argument("--results", default=os.path.join(results.ROOT, "results"))
    ap.add_argument("--skip-renders", action="store_true")
    args = ap.parse_args()
    tables = os.path.join(args.results, "tables")
    plots = os.path.join(args.results, "plots")
    plot_resolution(read(tables, "accuracy_vs_resolution"), plots)
    plot_bars(read(tables, "table2_teapot"), bench.PAPER_TABLE2, "table2_bars", plots,
              "Table II: OctArm vs teapot", 1)
    plot_bars(read(tables, "table3_bunny"), bench.PAPER_TABLE3, "table3_bars", plots, "Table III: OctArm vs bunny", 4)
    plot_objects(read(tables, "object_scaling"), plots)
    if not args.skip_renders:
        renders(args.build, plots)
    print("make_plots: wrote plots under %s" % os.path.relpath(plots, results.ROOT), file=sys.stderr)


if __name__ == "__main__":
    main()
