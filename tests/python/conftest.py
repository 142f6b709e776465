"""Shared fixtures for the Python suite (run by CTest: tests/python/CMakeLists.txt sets the paths)."""
import csv
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

import cdecom

SOURCE = Path(os.environ.get("CDECOM_SOURCE_DIR", Path(__file__).resolve().parents[2]))
BIN = Path(os.environ.get("CDECOM_BIN_DIR", SOURCE / "build" / "bin"))
DATASETS = SOURCE / "datasets"
TEAPOT = DATASETS / "cache" / "teapot.dae"


def require_teapot():
    if not TEAPOT.exists():
        pytest.skip("teapot.dae not fetched (scripts/fetch-datasets)")


@pytest.fixture(scope="session")
def teapot_scene():
    require_teapot()
    return cdecom.Scene.from_json(str(DATASETS / "scenes" / "teapot.json"))


@pytest.fixture(scope="session")
def sphere_scene():
    return cdecom.Scene.from_json(str(DATASETS / "scenes" / "sphere.json"))


def write_configs(path, q):
    """A configuration table as cdecom check reads it, %.17g so every double round-trips."""
    n = q.shape[1] // 3
    header = ",".join(f"{v}{i + 1}" for i in range(n) for v in ("kappa", "s", "phi"))
    with open(path, "w") as f:
        f.write(header + "\n")
        for row in q:
            f.write(",".join("%.17g" % v for v in row) + "\n")


def run_cli(*args):
    """Runs build/bin/cdecom; returns (exit status, stdout, stderr)."""
    p = subprocess.run([str(BIN / "cdecom"), *map(str, args)], capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def cli_error(*args):
    """The one-line message the CLI prints for bad input (exit status 2), without its prefix."""
    status, _, err = run_cli(*args)
    assert status == 2, err
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("cdecom: error: "), err
    return lines[0][len("cdecom: error: "):]


def cli_check(tmp_path, scene_json, q, method="exact", caps="flat"):
    """cdecom check on the scene's mesh and pose: (collision bool array, distance array, NaN if empty)."""
    import json
    scene_dir = Path(scene_json).parent
    s = json.loads(Path(scene_json).read_text())
    configs = tmp_path / "configs.csv"
    write_configs(configs, q)
    out = tmp_path / "out.csv"
    args = ["check", "--arm", scene_dir / s["arm"], "--mesh", scene_dir / s["mesh"],
            "--scale", repr(s.get("scale", 1.0)),
            "--rotate-rpy", ",".join(repr(float(v)) for v in s.get("rotate_rpy", [0, 0, 0])),
            "--translate", ",".join(repr(float(v)) for v in s.get("translate", [0, 0, 0])),
            "--configs", configs, "--method", method, "--caps", caps, "--out", out]
    status, _, err = run_cli(*args)
    assert status == 0, err
    with open(out) as f:
        rows = list(csv.DictReader(f))
    hit = np.array([r["collision"] == "1" for r in rows])
    dist = np.array([float(r["distance"]) if r["distance"] else np.nan for r in rows])
    return hit, dist
