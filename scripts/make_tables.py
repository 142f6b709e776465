#!/usr/bin/python3
"""The merge step: reads every shard of a profile (results/raw/PROFILE/shard-I-of-N.json, Google
Benchmark JSON from bench_methods) and writes the tables under RESULTS/tables as CSV + Markdown +
LaTeX with a .meta.json sidecar each. Usage:
    make_tables.py --build BUILD [--profile default] [--results RESULTS]
"""
import argparse
import json
import math
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "lib"))
import bench  # noqa: E402
import results  # noqa: E402


def fmt(x, sig=4):
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return ""
    if isinstance(x, int):
        return str(x)
    if x == 0:
        return "0"
    return "%.*g" % (sig, x)


def ms(c, key):
    v = c.get(key)
    return None if v is None else v / 1000.0


def family_of(spec):
    return spec.split(":")[0]


def resolution_of(spec):
    return int(spec.split(":")[1]) if ":" in spec else 0


def options_of(spec):
    """The options after N: (bounding volume or "", "refit" or "rebuild")."""
    opts = spec.split(":")[2:]
    mode = "refit" if "refit" in opts else "rebuild"
    bv = next((o for o in opts if o in ("aabb", "rss", "kios", "obbrss")), "obbrss" if family_of(spec) == "fcl-mesh" else "")
    return bv, mode


TESSELLATED = ("fcl-mesh", "bullet-gimpact", "ode-opcode")


def shard_provenance(contexts):
    """Per-shard context (each shard's own machine, sources and load) and the revision they share."""
    shards = [{k: c.get(k) for k in ("shard", "host_name", "cpu_model", "git_revision", "git_dirty", "date",
                                     "load_average_start", "load_average_end", "wall_seconds", "num_cpus")}
              for c in contexts]
    revs = sorted({str(c.get("git_revision")) for c in contexts})
    cpus = sorted({str(c.get("cpu_model")) for c in contexts})
    dirty = any(str(c.get("git_dirty")) == "true" for c in contexts) or any("dirty" in r for r in revs)
    return shards, (revs[0] if len(revs) == 1 else "mixed: " + ", ".join(revs)), \
        (cpus[0] if len(cpus) == 1 else "mixed: " + ", ".join(cpus)), dirty


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=os.path.join(results.ROOT, "build"))
    ap.add_argument("--profile", default="default")
    ap.add_argument("--results", default=os.path.join(results.ROOT, "results"))
    args = ap.parse_args()

    listing = subprocess.run([bench.bench_binary(args.build, "bench_methods"), "--profile", args.profile, "--list"],
                             capture_output=True, text=True, check=True).stdout.split()
    points, contexts, nshards = bench.load_points(args.results, args.profile, listing)
    ctx = contexts[0]
    cache = os.path.join(results.ROOT, "datasets", "cache")
    configs = os.path.join(results.ROOT, "datasets", "configs")
    dataset_files = [os.path.join(cache, f) for f in ("teapot.dae", "bunny.ply", "bunny-69k.obj")]
    dataset_files += [os.path.join(configs, f) for f in
                      ("paper_table2_teapot.csv", "paper_table3_bunny.csv", "table4_random100_teapot.csv")]
    dataset_files = [p for p in dataset_files if os.path.exists(p)]
    shards, shard_rev, shard_cpu, shard_dirty = shard_provenance(contexts)
    base_meta = results.provenance(args.build, datasets=dataset_files, extra={
        "merge_revision": results.source_state()[0],
        "shard_context": shards,
        "profile": args.profile, "shards": nshards, "benchmark_library": ctx.get("library_version", ""),
        "benchmark_host": ctx.get("host_name", ""), "benchmark_date": [c.get("date") for c in contexts],
        "configuration_seed": 2012,
        "bench_fingerprints": sorted({c.get("fingerprint", "") for c in contexts}),
        "source": "bench_methods (Google Benchmark JSON) under results/raw/%s" % args.profile})
    # The numbers were measured where and from what the shards ran, not where they were merged.
    base_meta["git_revision"] = shard_rev
    base_meta["git_dirty"] = shard_dirty or base_meta["git_dirty"]
    base_meta["cpu_model"] = shard_cpu
    tables = os.path.join(args.results, "tables")
    counters = {name: b for name, b in points.items()}
    methods = []
    for name in listing:
        if name.startswith("Random100/teapot/"):
            methods.append(name.split("/", 2)[2])

    def meta(extra=None):
        return dict(base_meta, **(extra or {}))

    # ---- Table I: space and build time per arm model --------------------------------------------
    rows = []
    desc = {"exact": "exact solid: 9 parameters + sub-arcs and culling spheres (PreparedArm)",
            "exact-nobvh": "exact solid, no object hierarchy", "paper": "the paper's algorithm as published"}
    for m in methods:
        c = counters["Random100/teapot/" + m]
        fam = family_of(m)
        bv, mode = options_of(m)
        d = desc.get(m, {"fcl-mesh": "FCL %s mesh, %%s triangles/section, %s" % (bv.upper(), mode),
                         "bullet-gimpact": "Bullet GImpact mesh, %%s triangles/section, %s" % mode,
                         "ode-opcode": "ODE OPCODE trimesh, %%s triangles/section, %s" % mode,
                         "cgal-points": "CGAL Kd-tree of %s points/section",
                         "fcl-capsules": "FCL capsule chain, %s capsules/section",
                         "fcl-octree": "FCL octree of %s mm voxels, 16-capsule chain"}.get(fam, "%s") % resolution_of(m))
        pm = bench.PAPER_MODEL_FOR.get(m)
        paper_space, paper_build = bench.PAPER_TABLE1[pm] if pm else (None, None)
        rebuild = ("no (kinematics only)" if fam in ("exact", "exact-nobvh", "paper") else
                   "refit (same topology, vertices moved)" if mode == "refit" and fam in TESSELLATED else "yes")
        rows.append([m, d, int(c["model_bytes"]), fmt(ms(c, "build_us_median")), fmt(ms(c, "build_us_p25")),
                     fmt(ms(c, "build_us_p75")), rebuild, "" if paper_space is None else paper_space,
                     "none" if pm == "exact" else fmt(paper_build)])
    results.write_table(os.path.join(tables, "table1_space_time"), bench.TABLES["table1_space_time"], rows, meta(),
                        "Table I: space (bytes the method keeps per arm configuration) and build time per configuration "
                        "(set_configuration, median and quartiles over the %d Table IV configurations, this machine). "
                        "paper_* columns: the paper's published figures, theirs on a 2.4 GHz machine (OPCODE mesh1 = "
                        "2,000, mesh2 = 8,000 triangles/section; exact = 9 floats)." % len(
                            [1 for _ in range(int(counters["Random100/teapot/exact"]["configs"]))]))

    # ---- Tables II and III ------------------------------------------------------------------------
    for stem, table, scene, first, paper in (("table2_teapot", "table2", "teapot", 1, bench.PAPER_TABLE2),
                                            ("table3_bunny", "table3", "bunny", 4, bench.PAPER_TABLE3)):
        rows = []
        for m in methods:
            for k in range(3):
                c = counters["Paper/%s/%s/%s/config%d" % (table, scene, m, first + k)]
                algo = bench.PAPER_ROW_FOR.get(m, "")
                rows.append([m, first + k, int(c["collision"]), fmt(ms(c, "single_us_median")),
                             fmt(ms(c, "single_us_p25")), fmt(ms(c, "single_us_p75")), fmt(ms(c, "build_us_median")),
                             fmt(ms(c, "query_us_median")), fmt(ms(c, "warm_us_median")), algo,
                             paper[algo][k] if algo else ""])
        reps = int(counters["Paper/%s/%s/exact/config%d" % (table, scene, first)].get("iterations", 0)) or ""
        results.write_table(os.path.join(tables, stem), bench.TABLES[stem], rows, meta(),
                            "Table %s: collision detection time (ms) per configuration against the %s, this machine: "
                            "cold single-shot = set_configuration + first collide after the method was moved to another "
                            "configuration and the CPU caches were flushed, median [p25, p75] of %s repetitions; "
                            "query_only = that first collide alone; warm = the same query repeated afterwards, apart. Configs %d-%d: free, "
                            "colliding with section 3, colliding with section 2 (datasets/configs). paper_ms: the paper's "
                            "published figure for paper_algorithm, THEIRS on a 2.4 GHz machine (not comparable in "
                            "absolute terms)." % ("II" if table == "table2" else "III", scene, reps, first, first + 2))

    # ---- Table IV ---------------------------------------------------------------------------------
    rows = []
    for m in methods:
        c = counters["Random100/teapot/" + m]
        algo = bench.PAPER_ROW_FOR.get(m, "")
        rows.append([m, int(c["configs"]), int(c["collisions"]), fmt(ms(c, "single_us_mean")),
                     fmt(ms(c, "single_us_median")), fmt(ms(c, "single_us_p25")), fmt(ms(c, "single_us_p75")),
                     fmt(ms(c, "build_us_median")), fmt(ms(c, "query_us_median")), fmt(ms(c, "warm_us_median")), algo,
                     bench.PAPER_TABLE4[algo] if algo else ""])
    results.write_table(os.path.join(tables, "table4_random100"), bench.TABLES["table4_random100"], rows, meta(),
                        "Table IV: time per collision check (ms) over the random configurations of "
                        "datasets/configs/table4_random100_teapot.csv against the teapot, each single-shot "
                        "(set_configuration + first collide), mean, median and quartiles; this machine. paper_mean_ms: "
                        "the paper's published average, THEIRS on a 2.4 GHz machine.")

    # ---- Accuracy and time vs resolution ---------------------------------------------------------
    rows = []
    sweep = [n for n in listing if n.startswith("Sweep/")]
    sweep_round = [n for n in listing if n.startswith("SweepRound/")]
    unresolved = {}
    for name in sweep + sweep_round:
        kind, scene, m = name.split("/", 2)
        caps = "round" if kind == "SweepRound" else "flat"
        c = counters[name]
        unresolved[scene + "/" + caps] = int(c["ref_unresolved"])

        def mm(key):
            v = c.get(key)
            return None if v is None else 1000.0 * v
        rows.append([scene, caps, m, family_of(m), resolution_of(m), int(c["configs"]), int(c["near_configs"]),
                     int(c["false_positives"]), int(c["false_negatives"]), fmt(c["fp_rate"]), fmt(c["fn_rate"]),
                     int(c["near_misclassified"]), fmt(mm("dist_abs_err_median")), fmt(mm("dist_abs_err_p95")),
                     fmt(mm("dist_abs_err_max")), fmt(ms(c, "single_us_median")), fmt(ms(c, "single_us_p25")),
                     fmt(ms(c, "single_us_p75")), fmt(ms(c, "build_us_median")), fmt(ms(c, "query_us_median")),
                     fmt(ms(c, "warm_us_median")), fmt(ms(c, "dist_single_us_median")), int(c["model_bytes"])])
    results.write_table(os.path.join(tables, "accuracy_vs_resolution"), bench.TABLES["accuracy_vs_resolution"], rows,
                        meta({"reference": "certified CGAL oracle (groundtruth/): verdicts and separation brackets; "
                                           "unresolved configurations excluded",
                              "oracle_unresolved": unresolved}),
                        "Accuracy and time vs resolution (N triangles or points per section, K capsules per section, "
                        "fcl-octree: R = voxel edge in mm, against 16 capsules per section) on "
                        "the same configurations for every method (caps: the exact solid's end caps the reference uses; "
                        "flat is the paper's solid, round = swept sphere, which capsule chains model): random ones plus near-contact ones (certified "
                        "clearance within 5%% of the smallest tube radius of contact). Reference: the certified CGAL "
                        "ground-truth oracle (groundtruth/); configurations it leaves unresolved are excluded from "
                        "every count (unresolved: %s). fp_rate over reference-free, fn_rate over reference-colliding "
                        "configurations. Distance errors (mm) over reference-free configurations: how far the "
                        "method's distance lies outside the oracle's certified separation bracket (0 inside it). "
                        ":refit = the same tessellation moved in place and the hierarchy refit. Times (ms, this "
                        "machine): single-shot collide (build + first query) median [p25, p75]; distance_single_shot = "
                        "a fresh build + distance." % unresolved)

    # ---- Object-resolution sweep (exact) ---------------------------------------------------------
    rows = []
    objs = [n for n in listing if n.startswith("Object/")]
    objs.sort(key=lambda n: counters[n]["object_triangles"])
    for name in objs:
        c = counters[name]
        rows.append([name.split("/")[1], int(c["object_triangles"]), int(c["closed"]), int(c["object_bytes"]),
                     fmt(c["prepare_ms"]), fmt(c["single_us_median"]), fmt(c["single_us_p25"]),
                     fmt(c["single_us_p75"]), fmt(c["query_us_median"]), fmt(c["warm_us_median"]),
                     fmt(c.get("dist_single_us_median")), int(c["collisions"]), int(c["configs"])])
    results.write_table(os.path.join(tables, "object_scaling"), bench.TABLES["object_scaling"], rows, meta(),
                        "Exact method vs object resolution: the 3,851- and 69,666-triangle bunnies (the latter posed "
                        "onto the former's bounding box), CGAL edge-collapse decimations of the latter "
                        "(bunny-69k-decN, about N triangles) and tessellated spheres of the sphere scene; random "
                        "configurations (seed 2012) of each scene's arm. Times in microseconds (this machine): "
                        "single-shot collide (prepare_arm + first query) median [p25, p75], first query alone, warm "
                        "repeat, single-shot distance. prepare_ms: the object BVH build, once per object.")

    # ---- Headline ratios ----------------------------------------------------------------------------
    rows = []
    t4 = lambda m: counters.get("Random100/teapot/" + m)  # noqa: E731
    ex = t4("exact")

    def ratio(label, num_name, num, den_name, den, basis):
        if num is None or den is None or den == 0:
            return
        rows.append([label, num_name, den_name, fmt(num / den, 3), fmt(num), fmt(den), basis])
    # Every method and variant interleaved in one process (Headline/teapot): each tessellated family's
    # fastest correct variant beside its rebuild (the paper's protocol), both against exact.
    head = counters.get("Headline/teapot")
    hrows = []
    if head:
        per = {}
        for k, v in head.items():
            if k.startswith("m=") and "|" in k:
                name, field = k[2:].split("|", 1)
                per.setdefault(name, {})[field] = v
        ex_h = per["exact"]["single_us_median"]
        sweep_of = {n.split("/", 2)[2]: counters[n] for n in sweep if n.startswith("Sweep/teapot/")}
        best = {}
        for name, f in per.items():
            fam = family_of(name)
            if fam in TESSELLATED or fam == "cgal-points":
                key = (fam, resolution_of(name))
                # A variant counts as correct only with the same verdicts as its rebuild on every configuration.
                if f["verdicts_differ_from_rebuild"] == 0 and (key not in best or
                                                                f["single_us_median"] < per[best[key]]["single_us_median"]):
                    best[key] = name
        order = sorted(per, key=lambda n: (family_of(n) != "exact", family_of(n), resolution_of(n), n))
        for name in order:
            f = per[name]
            bv, mode = options_of(name)
            fam = family_of(name)
            sw = sweep_of.get(name)
            wrong = "" if sw is None else int(sw["false_positives"] + sw["false_negatives"])
            alone = counters.get("Random100/teapot/" + name)
            ex_alone = counters.get("Random100/teapot/exact")
            hrows.append([name, fam, resolution_of(name) or "", bv, mode if fam in TESSELLATED else "",
                          fmt(ms(f, "single_us_median")), fmt(ms(f, "single_us_p25")), fmt(ms(f, "single_us_p75")),
                          fmt(ms(f, "build_us_median")), fmt(ms(f, "query_us_median")),
                          fmt(f["single_us_median"] / ex_h, 3),
                          fmt(ms(alone, "single_us_median")) if alone else "",
                          fmt(alone["single_us_median"] / ex_alone["single_us_median"], 3) if alone and ex_alone else "",
                          int(f["collisions"]), int(f["verdicts_differ_from_rebuild"]), wrong,
                          "yes" if best.get((fam, resolution_of(name))) == name else ""])
        for (fam, n), name in sorted(best.items()):
            f = per[name]
            base = "%s:%d" % (fam, n)
            label = "%s, fastest correct variant (%s) / exact, single-shot" % (base, name)
            ratio(label, name, ms(f, "single_us_median"), "exact", ms(per["exact"], "single_us_median"),
                  "Headline: Table IV set, all methods interleaved in one process (order shuffled per configuration, "
                  "seed %d); same verdicts as the rebuild on all %d configurations" %
                  (int(head["order_seed"]), int(head["configs"])))
            if name != base and base in per:
                ratio("%s, rebuild per configuration (the paper's protocol) / exact, single-shot" % base, base,
                      ms(per[base], "single_us_median"), "exact", ms(per["exact"], "single_us_median"),
                      "Headline: the same run; a new tessellation and hierarchy per configuration")
            alone, ex_alone = t4(name), t4("exact")
            if alone and ex_alone:
                # Interleaving leaves every method's data out of cache when its turn comes, which costs the
                # exact method (small, memory-bound queries) most: the same ratio with each method run alone.
                ratio("%s, fastest correct variant (%s) / exact, each measured alone" % (base, name), name,
                      ms(alone, "single_us_median"), "exact", ms(ex_alone, "single_us_median"),
                      "Table IV points: the same 100 configurations, each method in its own benchmark (sequential "
                      "shards), its data warm in cache from its own previous configuration")
        results.write_table(
            os.path.join(tables, "headline_comparison"), bench.TABLES["headline_comparison"], hrows,
            meta({"order_seed": int(head["order_seed"]), "configs": int(head["configs"])}),
            "Every method and variant on the %d Table IV configurations (teapot, flat caps) in ONE process, "
            "interleaved: for each configuration the methods run in an order shuffled with seed %d. single-shot = "
            "set_configuration (kinematics; or tessellation moved/new + hierarchy refit/rebuild) + first collide, "
            "ms, median [p25, p75], and ratio to exact in the same run; alone_*: the same method on the same set measured in its own benchmark (Table IV), where it was, whose caches hold its own data (interleaving costs the exact method's small memory-bound queries most). verdicts_differ: configurations where the variant's verdict differs from its "
            "family's rebuild variant at the same N (must be 0). sweep_misclassified: false positives + negatives "
            "against the certified oracle on the teapot sweep set (accuracy_vs_resolution), where the variant was "
            "swept. best: the family's fastest variant with identical verdicts at that N."
            % (int(head["configs"]), int(head["order_seed"])))

    # The tessellation's own cost (a new mesh vs the same mesh moved in place).
    trows = []
    for name in sorted([n for n in listing if n.startswith("Tessellate/")], key=lambda n: int(n.split("/")[1])):
        c = counters[name]
        trows.append([int(c["resolution"]), int(c["arm_triangles"]), int(c["arm_vertices"]),
                      fmt(ms(c, "new_us_median")), fmt(ms(c, "new_us_p25")), fmt(ms(c, "new_us_p75")),
                      fmt(ms(c, "move_us_median")), fmt(ms(c, "move_us_p25")), fmt(ms(c, "move_us_p75"))])
    if trows:
        results.write_table(os.path.join(tables, "tessellation_cost"), bench.TABLES["tessellation_cost"], trows, meta(),
                            "The arm's tessellation alone (ms, median [p25, p75] over the Table IV configurations): "
                            "a new mesh (vertices and triangles allocated and written, the rebuild protocol) against "
                            "the same mesh's vertices moved in place (the refit variants). N triangles per section; "
                            "the layout is fixed per arm from the sections' length ranges.")
    # Capsules at equal accuracy: the smallest K whose misclassifications on the sweep set are no more
    # than exact's; else the best K, stated.
    for kind, scene in sorted({tuple(n.split("/")[:2]) for n in sweep + sweep_round}):
        pool = sweep if kind == "Sweep" else sweep_round
        capname = "flat caps" if kind == "Sweep" else "round caps"
        exs = counters.get("%s/%s/exact" % (kind, scene))
        caps = sorted([n for n in pool if n.startswith("%s/%s/fcl-capsules:" % (kind, scene))],
                      key=lambda n: resolution_of(n.split("/", 2)[2]))
        if not exs or not caps:
            continue
        wrong = lambda c: c["false_positives"] + c["false_negatives"]  # noqa: E731
        k_of = lambda n: resolution_of(n.split("/", 2)[2])  # noqa: E731
        equal = [n for n in caps if wrong(counters[n]) <= wrong(exs)]
        if equal:
            picks = [(equal[0], "%s sweep set, %s (%d configurations): smallest K with no more misclassifications "
                      "than exact (%d)" % (scene, capname, int(counters[equal[0]]["configs"]), int(wrong(exs))))]
        else:
            best = min(wrong(counters[n]) for n in caps)
            first = [n for n in caps if wrong(counters[n]) == best][0]
            picks = [(first, "%s sweep set, %s: NO K reaches exact's accuracy (%d misclassified); smallest K with the "
                      "fewest, %d of %d misclassified%s"
                      % (scene, capname, int(wrong(exs)), int(best), int(counters[first]["configs"]),
                         " (the round capsule ends overshoot the flat tip)" if kind == "Sweep" else ""))]
            if caps[-1] != first:
                picks.append((caps[-1], "%s sweep set, %s: the finest K tested (distance error p95 %.3g mm), %d of %d "
                              "misclassified" % (scene, capname, 1000 * counters[caps[-1]].get("dist_abs_err_p95", float("nan")),
                                                 int(wrong(counters[caps[-1]])), int(counters[caps[-1]]["configs"]))))
        for pick, basis in picks:
            c = counters[pick]
            ratio("%s / exact at equal accuracy (%s), single-shot" % (pick.split("/")[2], capname), pick.split("/")[2],
                  ms(c, "single_us_median"), "exact", ms(exs, "single_us_median"), basis)
    if t4("paper"):
        ratio("paper (as published, ours) / exact, single-shot", "paper", ms(t4("paper"), "single_us_median"), "exact",
              ms(ex, "single_us_median"), "Table IV set, both on this machine")
        ratio("paper (as published, ours) / exact, mean", "paper", ms(t4("paper"), "single_us_mean"), "exact",
              ms(ex, "single_us_mean"), "Table IV set, mean like the paper's Table IV, both on this machine")
    ratio("paper's published CD-ECoM mean / our exact mean", "CD-ECoM (published)", bench.PAPER_TABLE4["CD-ECoM"],
          "exact", ms(ex, "single_us_mean"), "Table IV: theirs on a 2.4 GHz machine vs ours on this one (machines differ)")
    if t4("ode-opcode:8000"):
        ratio("ode-opcode:8000 / exact, single-shot mean", "ode-opcode:8000", ms(t4("ode-opcode:8000"), "single_us_mean"),
              "exact", ms(ex, "single_us_mean"), "Table IV set, the paper's baseline at its mesh2, this machine")
        ratio("published OPCODE mesh2 / published CD-ECoM", "OPCODE mesh2 (published)", bench.PAPER_TABLE4["OPCODE mesh2"],
              "CD-ECoM (published)", bench.PAPER_TABLE4["CD-ECoM"], "the paper's Table IV, for comparison with the row above")
    results.write_table(os.path.join(tables, "headline_ratios"), bench.TABLES["headline_ratios"], rows, meta(),
                        "Headline ratios (value = numerator / denominator; times in ms), this machine except the rows "
                        "marked published. Rows marked Headline come from one process with every method interleaved "
                        "(headline_comparison); the others from the sequential benchmark shards (Table IV set, sweeps).")
    print("make_tables: wrote %d tables under %s (profile %s, %d shards)" %
          (len(bench.TABLES), os.path.relpath(tables, results.ROOT), args.profile, nshards), file=sys.stderr)


if __name__ == "__main__":
    main()
