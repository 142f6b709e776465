"""The package: docstrings in help(cdecom), the example runs and writes its picture."""
import os
import pydoc
import subprocess
import sys
from pathlib import Path

import cdecom
from conftest import SOURCE, require_teapot


def test_help_shows_the_docstrings():
    text = pydoc.render_doc(cdecom, renderer=pydoc.plaintext)
    for needle in ["array-first", "class Exact", "collide(", "make_method(", "load_mesh(", "backbone(",
                   "tessellate(", "class Arm", "from_json(", "class Scene", "InputError", "GIL"]:
        assert needle in text, needle
    for name in cdecom.__all__:
        assert getattr(cdecom, name).__doc__, name


def test_the_example_runs_and_writes_a_png(tmp_path):
    require_teapot()
    out = tmp_path / "teapot.png"
    env = dict(os.environ, MPLBACKEND="Agg", PYTHONPATH=str(Path(cdecom.__file__).resolve().parents[1]))
    p = subprocess.run([sys.executable, str(SOURCE / "examples" / "python" / "teapot_scene.py"), "--out", str(out),
                        "--compare", "50"], capture_output=True, text=True, env=env, cwd=tmp_path)
    assert p.returncode == 0, p.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "10000 configurations" in p.stdout


def test_the_example_rejects_bad_arguments(tmp_path):
    env = dict(os.environ, PYTHONPATH=str(Path(cdecom.__file__).resolve().parents[1]))
    for bad in (["--compare", "-3"], ["--scene", str(tmp_path / "none.json")]):
        p = subprocess.run([sys.executable, str(SOURCE / "examples" / "python" / "teapot_scene.py"), *bad,
                            "--out", str(tmp_path / "x.png")], capture_output=True, text=True, cwd=tmp_path, env=env)
        assert p.returncode == 2 and len(p.stderr.strip().splitlines()) == 1, p.stderr
        assert not (tmp_path / "x.png").exists()
