#!/usr/bin/python3
"""results/tables/datasets.*: what each dataset mesh is, as `cdecom mesh-info` reads it."""
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "lib"))
import results  # noqa: E402

DATASETS = [
    ("teapot", "teapot.dae", "Newell teapot (assimp-testmodels), file units"),
    ("bunny", "bunny.ply", "Stanford bunny res3 (opencv-doc), metres"),
    ("bunny-69k", "bunny-69k.obj", "Stanford-style bunny (glmark2-data), normalised"),
]


def mesh_info(binary, path):
    out = subprocess.run([binary, "mesh-info", path], capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit("make_dataset_table: %s" % out.stderr.strip())
    info = {}
    for line in out.stdout.splitlines():
        key, _, value = line.partition(":")
        info[key.strip()] = value.strip()
    return info


def main():
    build = sys.argv[1] if len(sys.argv) > 1 else os.path.join(results.ROOT, "build")
    binary = os.path.join(build, "bin", "cdecom")
    cache = os.path.join(results.ROOT, "datasets", "cache")
    columns = ["dataset", "description", "triangles_read", "zero_area_dropped", "triangles_kept", "vertices",
               "closed", "size_x", "size_y", "size_z"]
    rows, paths = [], []
    for name, file, description in DATASETS:
        path = os.path.join(cache, file)
        info = mesh_info(binary, path)
        size = info["size"].split()
        rows.append([name, description, info["triangles read"], info["zero-area dropped"], info["triangles kept"],
                     info["vertices"].split()[0], info["closed"].split()[0], *size])
        paths.append(path)
    stem = os.path.join(results.ROOT, "results", "tables", "datasets")
    results.write_table(stem, columns, rows, results.provenance(build, datasets=paths),
                        "Datasets as loaded by cdecom mesh-info")
    print("make_dataset_table: wrote %s.{csv,md,tex,meta.json}" % os.path.relpath(stem, results.ROOT), file=sys.stderr)


if __name__ == "__main__":
    main()
