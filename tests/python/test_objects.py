"""Arm, Mesh, Scene and load_mesh: the io layer's rules, messages equal to the CLI's, views."""
import gc
import json
import math

import numpy as np
import pytest

import cdecom
from conftest import DATASETS, TEAPOT, cli_error, require_teapot

OCTARM = DATASETS / "arms" / "octarm.json"


def tetrahedron():
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=float)
    t = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])  # outward, counter-clockwise
    return v, t


def test_arm_from_json_matches_the_file():
    arm = cdecom.Arm.from_json(str(OCTARM))
    doc = json.loads(OCTARM.read_text())
    assert arm.sections == len(doc["sections"]) and arm.dof == 3 * arm.sections
    np.testing.assert_array_equal(arm.radii, [s["radius"] for s in doc["sections"]])
    np.testing.assert_array_equal(arm.length_max, [s["length_max"] for s in doc["sections"]])


def test_arm_constructor_uses_the_file_rules():
    arm = cdecom.Arm([0.04, 0.03], length_min=[0.1, 0.1], length_max=[0.3, 0.2], curvature_max=[5, 6])
    assert arm.sections == 2 and arm.length_min is not None
    assert cdecom.Arm([0.04]).length_max is None
    with pytest.raises(cdecom.InputError, match=r"^Arm: sections\[1\]\.radius: must be a finite number > 0"):
        cdecom.Arm([0.04, -0.03])
    with pytest.raises(cdecom.InputError, match=r"^Arm: sections\[0\]\.radius: must be a finite number"):
        cdecom.Arm([float("nan")])
    with pytest.raises(cdecom.InputError, match=r"length_min must be <= length_max"):
        cdecom.Arm([0.04], length_min=[0.3], length_max=[0.2])
    with pytest.raises(cdecom.InputError, match=r"give both length_min and length_max"):
        cdecom.Arm([0.04], length_min=[0.3])
    with pytest.raises(cdecom.InputError, match=r"one value per section"):
        cdecom.Arm([0.04, 0.03], length_max=[0.3])
    with pytest.raises(TypeError):
        cdecom.Arm(["a"])


def test_bad_arm_file_message_is_the_clis(tmp_path):
    bad = tmp_path / "arm.json"
    bad.write_text('{"sections": [{"radius": 0.04}, {"radius": -1}]}')
    configs = tmp_path / "c.csv"
    configs.write_text("kappa1,s1,phi1,kappa2,s2,phi2\n0,0.3,0,0,0.3,0\n")
    mesh = tmp_path / "t.obj"
    mesh.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    expected = cli_error("check", "--arm", bad, "--mesh", mesh, "--configs", configs)
    with pytest.raises(cdecom.InputError) as e:
        cdecom.Arm.from_json(str(bad))
    assert str(e.value) == expected


@pytest.mark.parametrize("content", ["", "v 0 0 0\nv 1 0\nf 1 2 3\n", "not a mesh at all\n"])
def test_bad_mesh_message_is_the_clis(tmp_path, content):
    path = tmp_path / "bad.obj"
    path.write_text(content)
    expected = cli_error("mesh-info", path)
    with pytest.raises(cdecom.InputError) as e:
        cdecom.load_mesh(str(path))
    assert str(e.value) == expected


def test_missing_mesh_and_bad_pose_messages_are_the_clis(tmp_path):
    missing = tmp_path / "none.obj"
    with pytest.raises(cdecom.InputError) as e:
        cdecom.load_mesh(str(missing))
    assert str(e.value) == cli_error("mesh-info", missing)
    mesh = tmp_path / "t.obj"
    mesh.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    with pytest.raises(cdecom.InputError) as e:
        cdecom.load_mesh(str(mesh), scale=-2.0)
    assert str(e.value) == cli_error("mesh-info", mesh, "--scale", "-2")
    with pytest.raises(cdecom.InputError, match="rotate_rpy: expected three numbers"):
        cdecom.load_mesh(str(mesh), rotate_rpy=(1, 2))


def rpy_matrix(r, p, y):
    cx, sx, cy, sy, cz, sz = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    return rz @ ry @ rx  # about fixed x, then y, then z


def test_pose_is_scale_then_rpy_then_translate(tmp_path):
    mesh = tmp_path / "t.obj"
    mesh.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n")
    plain = cdecom.load_mesh(str(mesh))
    rpy, t, s = (0.3, -0.7, 1.1), (0.5, -1.0, 2.0), 2.5
    posed = cdecom.load_mesh(str(mesh), scale=s, rotate_rpy=rpy, translate=t)
    expected = (s * plain.vertices) @ rpy_matrix(*rpy).T + np.array(t)
    np.testing.assert_allclose(posed.vertices, expected, rtol=0, atol=1e-15)
    np.testing.assert_array_equal(posed.triangles, plain.triangles)
    assert plain.closed and posed.closed


def test_vertices_and_triangles_are_read_only_views():
    v, t = tetrahedron()
    mesh = cdecom.Mesh(v, t)
    a, b = mesh.vertices, mesh.vertices
    assert a.dtype == np.float64 and a.shape == (4, 3)
    assert mesh.triangles.dtype == np.int32 and mesh.triangles.shape == (4, 3)
    assert not a.flags.owndata and np.shares_memory(a, b)  # the mesh's own storage, twice
    assert not a.flags.writeable and not mesh.triangles.flags.writeable
    assert not np.shares_memory(a, v)  # the constructor copies its input
    with pytest.raises(ValueError):
        a[0, 0] = 1.0
    np.testing.assert_array_equal(a, v)
    np.testing.assert_array_equal(mesh.triangles, t)


def test_a_view_keeps_its_mesh_alive():
    v, t = tetrahedron()
    view = cdecom.Mesh(v * 3.0, t).vertices
    gc.collect()
    _ = [np.zeros(1000) for _ in range(100)]
    np.testing.assert_array_equal(view, v * 3.0)


def test_closedness():
    v, t = tetrahedron()
    assert cdecom.Mesh(v, t).closed
    assert not cdecom.Mesh(v, t[:3]).closed
    flipped = t.copy()
    flipped[0] = flipped[0][::-1]
    assert not cdecom.Mesh(v, flipped).closed


def test_mesh_from_arrays_errors():
    v, t = tetrahedron()
    with pytest.raises(cdecom.InputError, match=r"^Mesh: triangles\[2\]: index 4 out of range \(4 vertices\)"):
        cdecom.Mesh(v, np.array([[0, 1, 2], [0, 1, 3], [1, 2, 4]]))
    bad = v.copy()
    bad[3, 1] = np.inf
    with pytest.raises(cdecom.InputError, match=r"^Mesh: vertices\[3\]: coordinates must be finite"):
        cdecom.Mesh(bad, t)
    with pytest.raises(cdecom.InputError, match=r"^Mesh: triangles\[0\]: zero area"):
        cdecom.Mesh(v, np.array([[0, 1, 1]]))
    with pytest.raises(cdecom.InputError, match=r"vertices: expected shape \(n, 3\)"):
        cdecom.Mesh(v[:, :2], t)
    with pytest.raises(cdecom.InputError, match="at least one triangle"):
        cdecom.Mesh(v, np.zeros((0, 3), dtype=int))
    with pytest.raises(TypeError):
        cdecom.Mesh(v, t.astype(float))
    with pytest.raises(TypeError):
        cdecom.Mesh(v.astype(complex), t)


def test_scene_equals_its_mesh_loaded_with_its_pose(teapot_scene):
    doc = json.loads((DATASETS / "scenes" / "teapot.json").read_text())
    mesh = cdecom.load_mesh(str(TEAPOT), scale=doc["scale"], rotate_rpy=doc["rotate_rpy"], translate=doc["translate"])
    np.testing.assert_array_equal(teapot_scene.mesh.vertices, mesh.vertices)
    np.testing.assert_array_equal(teapot_scene.mesh.triangles, mesh.triangles)
    assert teapot_scene.closed == mesh.closed
    assert mesh.triangles_read == len(mesh) + mesh.degenerate_dropped
    np.testing.assert_array_equal(teapot_scene.arm.radii, cdecom.Arm.from_json(str(OCTARM)).radii)


def test_bad_scene_message(tmp_path):
    bad = tmp_path / "scene.json"
    bad.write_text('{"name": "x", "bogus": 1}')
    with pytest.raises(cdecom.InputError) as e:
        cdecom.Scene.from_json(str(bad))
    assert str(e.value) == f'{bad}: unknown key "bogus"'


def test_random_configurations_are_seeded_and_in_range():
    arm = cdecom.Arm.from_json(str(OCTARM))
    q = arm.random(500, seed=7)
    assert q.shape == (500, 9) and q.dtype == np.float64
    np.testing.assert_array_equal(q, arm.random(500, seed=7))
    assert not np.array_equal(q, arm.random(500, seed=8))
    k, s, phi = q[:, 0::3], q[:, 1::3], q[:, 2::3]
    assert np.all(np.abs(k) <= arm.curvature_max) and np.all(s >= arm.length_min) and np.all(s <= arm.length_max)
    assert np.all(phi >= -math.pi) and np.all(phi < math.pi)
    with pytest.raises(cdecom.InputError, match="sections"):
        cdecom.Arm([0.04]).random(3, seed=1)
