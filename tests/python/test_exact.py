"""Exact: analytic cases, a brute-force lower bound, identity with the C++ API (cdecom check),
batch equal to the loop, and every error path."""
import math

import numpy as np
import pytest

import cdecom
from conftest import DATASETS, cli_check

W = 0.05


def plane_mesh(axis, offset, half=5.0):
    """Two triangles of the plane {x_axis = offset}, a square of side 2*half about the z axis, open."""
    a, b = [i for i in range(3) if i != axis]
    v = np.zeros((4, 3))
    for k, (u, w) in enumerate([(-half, -half), (half, -half), (half, half), (-half, half)]):
        v[k, axis], v[k, a], v[k, b] = offset, u, w
    return cdecom.Mesh(v, np.array([[0, 1, 2], [0, 2, 3]]))


def straight(length):
    return np.array([0.0, length, 0.0])


@pytest.mark.parametrize("gap", [0.2, 0.01, 1e-6])
def test_straight_tube_beside_a_plane(gap):
    arm = cdecom.Arm([W])
    exact = cdecom.Exact(plane_mesh(0, W + gap), arm=arm)
    d = exact.distance(straight(0.3))
    assert not exact.collide(straight(0.3)) and not d.collision
    assert d.distance == pytest.approx(gap, abs=1e-12)
    assert d.on_object[0] == pytest.approx(W + gap, abs=1e-12)
    assert np.linalg.norm(d.on_arm - d.on_object) == pytest.approx(d.distance, abs=1e-12)
    assert exact.collide(straight(0.3)) == (d.distance == 0)


def test_touching_and_crossing_count_as_collision():
    arm = cdecom.Arm([W])
    for offset in (W, W * 0.5, 0.0):
        exact = cdecom.Exact(plane_mesh(0, offset), arm=arm)
        assert exact.collide(straight(0.3))
        d = exact.distance(straight(0.3))
        assert d.collision and d.distance == 0


@pytest.mark.parametrize("caps,expected", [("flat", 0.1), ("round", 0.1 - W)])
def test_plane_above_the_tip_sees_the_cap(caps, expected):
    exact = cdecom.Exact(plane_mesh(2, 0.4), arm=cdecom.Arm([W]), caps=caps)
    d = exact.distance(straight(0.3))
    assert d.distance == pytest.approx(expected, abs=1e-12) and d.section == 0


def test_quarter_circle_tip_against_a_plane():
    # kappa > 0 bends toward -x (centre of curvature at -x/kappa): after a quarter turn the tip
    # points along -x at (-1/kappa, 0, 1/kappa); its flat end disc faces a plane x = -1/kappa - h.
    kappa, h = 4.0, 0.07
    q = np.array([kappa, math.pi / (2 * kappa), 0.0])
    exact = cdecom.Exact(plane_mesh(0, -1 / kappa - h), arm=cdecom.Arm([W]))
    assert exact.distance(q).distance == pytest.approx(h, abs=1e-12)


def test_backbone_matches_the_closed_form():
    kappa, s, phi = 3.0, 0.4, 0.6
    pts = cdecom.backbone(np.array([kappa, s, phi, 0.0, 0.2, 0.0]), 11)
    assert pts.shape == (2, 11, 3)
    sigma = np.linspace(0, s, 11)
    x, z = (np.cos(kappa * sigma) - 1) / kappa, np.sin(kappa * sigma) / kappa
    c, sn = math.cos(phi), math.sin(phi)
    np.testing.assert_allclose(pts[0], np.stack([c * x, sn * x, z], axis=1), atol=1e-14)
    np.testing.assert_allclose(pts[1, 0], pts[0, -1], atol=1e-15)  # sections meet
    # the straight second section continues along the first section's tip tangent
    tangent = np.array([-c * math.sin(kappa * s), -sn * math.sin(kappa * s), math.cos(kappa * s)])
    np.testing.assert_allclose(pts[1, -1], pts[0, -1] + 0.2 * tangent, atol=1e-14)
    with pytest.raises(cdecom.InputError, match="points_per_section"):
        cdecom.backbone(straight(0.3), 1)
    with pytest.raises(cdecom.InputError, match="section 1: length s must be > 0"):
        cdecom.backbone(straight(-0.3), 5)


def test_separation_never_exceeds_a_sampled_pair(teapot_scene):
    # Brute force: the round-cap solid is the union of the balls of radius w about the backbone,
    # so for every backbone point b and object vertex v the solid has a point at |b - v| - w from v:
    # the separation is at most that, and a vertex inside a ball (negative gap) means a collision.
    exact = cdecom.Exact(teapot_scene, caps="round")
    radii = teapot_scene.arm.radii
    v = teapot_scene.mesh.vertices
    q = teapot_scene.arm.random(60, seed=11)
    d = exact.distance(q)
    checked = 0
    for k in range(len(q)):
        pts = cdecom.backbone(q[k], 40)
        gap = min((np.linalg.norm(pts[i][:, None, :] - v[None, :, :], axis=2) - radii[i]).min()
                  for i in range(len(radii)))
        assert d.distance[k] <= max(gap, 0.0) + 1e-12
        if gap < 0:
            assert d.collision[k]
        if not d.collision[k]:
            checked += 1
            assert np.linalg.norm(d.on_arm[k] - d.on_object[k]) == pytest.approx(d.distance[k], abs=1e-12)
            tri = v[teapot_scene.mesh.triangles[d.triangle[k]]]
            normal = np.cross(tri[1] - tri[0], tri[2] - tri[0])
            assert abs(np.dot(d.on_object[k] - tri[0], normal)) <= 1e-12 * np.linalg.norm(normal)
    assert 0 < checked < len(q)  # both kinds occur
    np.testing.assert_array_equal(d.collision, exact.collide(q))
    np.testing.assert_array_equal(d.collision, d.distance == 0)


@pytest.mark.parametrize("caps", ["flat", "round"])
def test_identical_to_the_cpp_api(tmp_path, teapot_scene, caps):
    # cdecom check runs the same core from C++ on the same doubles (%.17g round-trips).
    exact = cdecom.Exact(teapot_scene, caps=caps)
    pool = teapot_scene.arm.random(3000, seed=3)
    outer = pool[exact.distance(pool).section > 0][:40]  # most configurations meet section 1 first
    q = np.vstack([pool[:150], outer,
                   np.loadtxt(DATASETS / "configs" / "paper_table2_teapot.csv", delimiter=",", skiprows=1)])
    hit, dist = cli_check(tmp_path, DATASETS / "scenes" / "teapot.json", q, "exact", caps)
    np.testing.assert_array_equal(exact.collide(q), hit)
    np.testing.assert_array_equal(exact.distance(q).distance, dist)
    assert 0 < hit.sum() < len(q)


def test_batch_equals_the_loop_for_every_thread_count(sphere_scene):
    exact = cdecom.Exact(sphere_scene)
    q = sphere_scene.arm.random(301, seed=5)
    loop_hit = np.array([exact.collide(row) for row in q])
    loop = [exact.distance(row) for row in q]
    for threads in (0, 1, 2, 7):
        np.testing.assert_array_equal(exact.collide(q, threads=threads), loop_hit)
        b = exact.distance(q, threads=threads)
        assert len(b) == len(q)
        np.testing.assert_array_equal(b.distance, [d.distance for d in loop])
        np.testing.assert_array_equal(b.collision, [d.collision for d in loop])
        np.testing.assert_array_equal(b.section, [d.section for d in loop])
        np.testing.assert_array_equal(b.triangle, [d.triangle for d in loop])
        np.testing.assert_array_equal(b.on_arm, [d.on_arm for d in loop])
        np.testing.assert_array_equal(b.on_object, [d.on_object for d in loop])
    assert b.collision.dtype == np.bool_ and b.section.dtype == np.int32 and b.on_arm.shape == (301, 3)
    assert exact.collide(q[:0]).shape == (0,)


def test_containment_counts_for_a_closed_object(sphere_scene):
    exact = cdecom.Exact(sphere_scene)
    surfaces = cdecom.Exact(sphere_scene, containment=False)
    assert exact.closed
    # A short arm entirely inside the sphere (centre 0.41 above the base, radius 0.18) cannot be
    # reached from the base; move the object instead: the base inside a small sphere.
    inside = cdecom.Mesh(sphere_scene.mesh.vertices - np.array([0, 0, 0.41]), sphere_scene.mesh.triangles)
    q = np.array([0.0, 0.01, 0.0, 0.0, 0.01, 0.0, 0.0, 0.01, 0.0])
    e_in = cdecom.Exact(inside, arm=sphere_scene.arm)
    s_in = cdecom.Exact(inside, arm=sphere_scene.arm, containment=False)
    assert e_in.collide(q) and not s_in.collide(q)
    assert e_in.distance(q).triangle == -1
    assert exact.collide(q) == surfaces.collide(q)


def test_inputs_in_other_layouts_give_the_same_answers(sphere_scene):
    exact = cdecom.Exact(sphere_scene)
    q = sphere_scene.arm.random(40, seed=9)
    expected = exact.collide(q)
    np.testing.assert_array_equal(exact.collide(q.tolist()), expected)           # nested lists
    np.testing.assert_array_equal(exact.collide(np.asfortranarray(q)), expected)  # not C-contiguous
    wide = np.zeros((40, 18))
    wide[:, ::2] = q
    np.testing.assert_array_equal(exact.collide(wide[:, ::2]), expected)         # strided view
    assert exact.collide(q[3].tolist()) == expected[3]
    assert isinstance(exact.collide(q[3]), bool)


def test_configuration_errors_raise_with_the_rule(sphere_scene):
    exact = cdecom.Exact(sphere_scene)
    good = sphere_scene.arm.random(4, seed=1)
    with pytest.raises(cdecom.InputError, match=r"expected shape \(9,\) or \(m, 9\) .* got shape \(8,\)"):
        exact.collide(good[0][:8])
    with pytest.raises(cdecom.InputError, match=r"got shape \(2, 2, 9\)"):
        exact.collide(good.reshape(2, 2, 9))
    with pytest.raises(cdecom.InputError, match=r"got shape \(\)"):
        exact.distance(np.float64(1.0))
    with pytest.raises(TypeError, match="complex"):
        exact.collide(good.astype(complex))
    with pytest.raises(TypeError, match="bool"):
        exact.collide(np.ones(9, dtype=bool))
    with pytest.raises(TypeError):
        exact.collide("0,0.3,0")
    bad = good.copy()
    bad[2, 4] = -0.1  # s2 of configuration 3
    with pytest.raises(cdecom.InputError, match=r"^configuration 3: section 2: length s must be > 0 \(got -0.1"):
        exact.collide(bad)
    with pytest.raises(cdecom.InputError, match=r"^configuration 3: section 2: length s must be > 0"):
        exact.distance(bad)
    with pytest.raises(cdecom.InputError, match=r"^section 2: length s must be > 0"):
        exact.collide(bad[2])
    bad[2, 4] = np.nan
    with pytest.raises(cdecom.InputError, match=r"^section 2: length s must be finite"):
        exact.distance(bad[2])
    bent = good[0].copy()
    bent[0] = 1.5 / sphere_scene.arm.radii[0]  # |kappa| w = 1.5: flat caps fold, round caps do not
    with pytest.raises(cdecom.InputError, match=r"^section 1: flat caps need \|kappa\|\*w < 1"):
        exact.collide(bent)
    cdecom.Exact(sphere_scene, caps="round").collide(bent)
    with pytest.raises(cdecom.InputError, match="threads"):
        exact.collide(good, threads=-1)


def test_constructor_errors(sphere_scene):
    with pytest.raises(cdecom.InputError, match=r"--caps 'square': cap model must be 'flat' or 'round'"):
        cdecom.Exact(sphere_scene, caps="square")
    with pytest.raises(cdecom.InputError, match="needs arm="):
        cdecom.Exact(sphere_scene.mesh)
    with pytest.raises(TypeError, match="Scene or a cdecom.Mesh"):
        cdecom.Exact("teapot")


def test_tessellation_lies_inside_the_exact_solid(sphere_scene):
    arm = sphere_scene.arm
    q = arm.random(1, seed=4)[0]
    mesh = cdecom.tessellate(q, 2000, arm)
    assert mesh.closed and mesh.vertices.shape[1] == 3
    # Its vertices lie on the exact surface: within w of the backbone, and at w from some point.
    pts = cdecom.backbone(q, 400)
    spacing = np.max(np.linalg.norm(np.diff(pts, axis=1), axis=2))
    nearest = np.min(np.linalg.norm(mesh.vertices[:, None, :] - pts.reshape(-1, 3)[None, :, :], axis=2), axis=1)
    assert nearest.max() <= arm.radii.max() + spacing
    assert cdecom.Exact(mesh, arm=arm).collide(q)  # vertices on the surface touch the solid
    with pytest.raises(cdecom.InputError):
        cdecom.tessellate(q, 4, arm)


def test_check_motion_sliding_beside_a_plane_is_free_with_its_clearance():
    # A straight section growing from 0.2 m to 0.4 m beside the plane x = W + gap: its clearance
    # stays exactly gap, so the motion is free and the certified bound is positive and at most gap.
    gap = 0.01
    exact = cdecom.Exact(plane_mesh(0, W + gap), arm=cdecom.Arm([W]))
    r = exact.check_motion(straight(0.2), straight(0.4))
    assert not r.collision and not r and r.witness_tau == -1
    assert 0 < r.clearance_bound <= gap + 1e-12
    assert r.queries >= 2 and r.bound > 0


def test_check_motion_never_misses_what_dense_sampling_finds(teapot_scene):
    # Random motions in the teapot scene: wherever 1,001 evenly spaced states find a colliding one,
    # the certified check reports a collision, and its witness state really touches the object.
    exact = cdecom.Exact(teapot_scene)
    q0, q1 = teapot_scene.arm.random(30, seed=7), teapot_scene.arm.random(30, seed=8)
    q1 = q0 + 0.2 * (q1 - q0)  # short motions, so both outcomes occur
    taus = np.linspace(0.0, 1.0, 1001)
    outcomes = set()
    for a, b in zip(q0, q1):
        r = exact.check_motion(a, b)
        sampled = exact.collide(a + taus[:, None] * (b - a)).any()
        if sampled:
            assert r.collision
        if r.collision and not r.exhausted:
            assert exact.distance(a + r.witness_tau * (b - a)).distance <= 1e-9
        if not r.collision:
            assert r.clearance_bound > 0 and not sampled
        outcomes.add(bool(r.collision))
    assert outcomes == {True, False}


def test_check_motion_errors_raise_with_the_rule(sphere_scene):
    exact = cdecom.Exact(sphere_scene)
    q = sphere_scene.arm.random(2, seed=1)
    with pytest.raises(cdecom.InputError, match="one configuration"):
        exact.check_motion(q, q[0])
    bad = q[1].copy()
    bad[1] = -0.1  # s1 < 0
    with pytest.raises(cdecom.InputError):
        exact.check_motion(q[0], bad)


def u_turn(radius, lengths=(0.3, 0.2)):
    """Section 1 straight up, section 2 a U-turn of the given radius (bend pi), section 3 straight
    down beside section 1: backbones 2*radius apart."""
    return np.array([0.0, lengths[0], 0.0, 1 / radius, math.pi * radius, 0.0, 0.0, lengths[1], 0.0])


def test_self_distance_of_a_u_turn_is_the_known_gap():
    arm = cdecom.Arm([0.02, 0.01, 0.01])
    exact = cdecom.Exact(plane_mesh(0, 5.0), arm=arm)  # an object far away
    d = exact.self_distance(u_turn(0.06))
    assert not d and d.exact and (d.section_a, d.section_b) == (0, 2)
    assert d.distance == pytest.approx(2 * 0.06 - 0.02 - 0.01, abs=1e-12)
    assert np.linalg.norm(d.on_a - d.on_b) == pytest.approx(d.distance, abs=1e-12)
    tight = exact.self_distance(u_turn(0.014))  # 2R = 0.028 < w1 + w3
    assert tight.collision and tight.distance == 0
    batch = exact.self_distance(np.array([u_turn(0.06), u_turn(0.014)]), threads=2)
    assert [b.distance for b in batch] == [d.distance, 0.0]


def test_check_motion_counts_self_collision_only_when_asked():
    exact = cdecom.Exact(plane_mesh(0, 5.0), arm=cdecom.Arm([0.02, 0.01, 0.01]))
    q0, q1 = u_turn(0.06), u_turn(0.014)  # the U-turn tightens until section 3 meets section 1
    assert not exact.check_motion(q0, q1)
    r = exact.check_motion(q0, q1, self_collision=True)
    assert r.collision and 0 < r.witness_tau <= 1
    q = q0 + r.witness_tau * (q1 - q0)
    assert exact.self_distance(q).collision
