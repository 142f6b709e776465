"""make_method: every method of the interface, answers identical to cdecom check --method, the
same names and messages, batch equal to the loop."""
import numpy as np
import pytest

import cdecom
from conftest import DATASETS, cli_check, cli_error

# Every family, the :refit variants and FCL's bounding volumes (baselines/README.md).
METHODS = [
    "exact", "exact-nobvh", "paper",
    "fcl-mesh:2000", "fcl-mesh:2000:refit", "fcl-mesh:2000:aabb", "fcl-mesh:2000:rss", "fcl-mesh:2000:kios",
    "fcl-mesh:2000:aabb:refit", "fcl-capsules:8", "fcl-octree:10:8",
    "bullet-gimpact:2000", "bullet-gimpact:2000:refit",
    "ode-opcode:2000", "ode-opcode:2000:refit",
    "cgal-points:2000",
]


@pytest.fixture(scope="module")
def configs(teapot_scene):
    return teapot_scene.arm.random(24, seed=13)


@pytest.mark.parametrize("spec", METHODS)
def test_every_method_answers_as_cdecom_check(tmp_path, teapot_scene, configs, spec):
    hit, dist = cli_check(tmp_path, DATASETS / "scenes" / "teapot.json", configs, spec)
    method = cdecom.make_method(spec, "flat").prepare(teapot_scene)
    assert method.name.split(":")[0] == spec.split(":")[0]
    np.testing.assert_array_equal(method.collide(configs), hit)
    d = method.distance(configs)
    np.testing.assert_array_equal(np.isnan(d), np.isnan(dist))
    np.testing.assert_array_equal(d[~np.isnan(d)], dist[~np.isnan(dist)])
    # one configuration at a time: the same answers, None where the method has no distance
    single = [method.distance(q) for q in configs[:4]]
    assert [s is None for s in single] == list(np.isnan(d[:4]))
    assert [method.collide(q) for q in configs[:4]] == list(hit[:4])
    assert method.object_bytes > 0 and method.model_bytes > 0


def test_make_method_with_an_object_is_prepared(teapot_scene, configs):
    a = cdecom.make_method("fcl-mesh:2000:refit", object=teapot_scene)
    b = cdecom.make_method("fcl-mesh:2000:refit").prepare(teapot_scene.mesh, arm=teapot_scene.arm)
    assert a.prepared and b.prepared
    np.testing.assert_array_equal(a.collide(configs), b.collide(configs))


def test_exact_method_equals_exact_class(teapot_scene, configs):
    for caps in ("flat", "round"):
        m = cdecom.make_method("exact", caps, object=teapot_scene)
        e = cdecom.Exact(teapot_scene, caps=caps)
        np.testing.assert_array_equal(m.collide(configs), e.collide(configs))
        np.testing.assert_array_equal(m.distance(configs), e.distance(configs).distance)


def test_names_and_messages_are_the_clis(tmp_path):
    for spec, caps in [("bogus", "flat"), ("fcl-mesh:3", "flat"), ("fcl-mesh:2000:wobbly", "flat"),
                       ("paper", "round"), ("exact:5", "flat")]:
        arm = tmp_path / "arm.json"
        arm.write_text('{"sections": [{"radius": 0.04}]}')
        configs = tmp_path / "c.csv"
        configs.write_text("kappa1,s1,phi1\n0,0.3,0\n")
        mesh = tmp_path / "t.obj"
        mesh.write_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
        expected = cli_error("check", "--arm", arm, "--mesh", mesh, "--configs", configs,
                             "--method", spec, "--caps", caps)
        with pytest.raises(cdecom.InputError) as e:
            cdecom.make_method(spec, caps)
        assert str(e.value) == expected


def test_method_errors(teapot_scene, configs):
    m = cdecom.make_method("fcl-mesh:2000")
    with pytest.raises(cdecom.InputError, match="call prepare"):
        m.collide(configs[0])
    m.prepare(teapot_scene)
    with pytest.raises(cdecom.InputError, match=r"got shape \(3,\)"):
        m.collide(configs[0][:3])
    bad = configs[:3].copy()
    bad[1, 1] = 0.0
    with pytest.raises(cdecom.InputError, match=r"^configuration 2: section 1: length s must be > 0"):
        m.collide(bad)
    with pytest.raises(cdecom.InputError, match=r"^section 1: length s must be > 0"):
        m.distance(bad[1])
    with pytest.raises(TypeError):
        m.prepare("teapot")
    # after an error the method still answers as before
    np.testing.assert_array_equal(m.collide(configs[:3]), cdecom.make_method("fcl-mesh:2000", object=teapot_scene).collide(configs[:3]))


def test_self_collide_in_each_methods_own_model(teapot_scene):
    """The U-turn of test_exact: free at 2R − w1 − w3 = 9 cm, colliding when 2R < w1 + w3."""
    arm = cdecom.Arm([0.02, 0.01, 0.01])
    free = np.array([0.0, 0.3, 0.0, 1 / 0.06, np.pi * 0.06, 0.0, 0.0, 0.2, 0.0])
    tight = np.array([0.0, 0.3, 0.0, 1 / 0.014, np.pi * 0.014, 0.0, 0.0, 0.2, 0.0])
    for spec in ("exact", "fcl-capsules:16", "fcl-octree:20:16", "fcl-mesh:2000"):
        method = cdecom.make_method(spec, "flat", teapot_scene, arm=arm)
        assert method.self_collide(free) is False and method.self_collide(tight) is True, spec
        np.testing.assert_array_equal(method.self_collide(np.array([free, tight, free])), [False, True, False])
    with pytest.raises(cdecom.InputError, match="no self-collision version"):
        cdecom.make_method("bullet-gimpact:2000", "flat", teapot_scene, arm=arm).self_collide(free)
