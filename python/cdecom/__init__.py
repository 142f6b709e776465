"""cdecom: exact collision detection for multi-section constant-curvature continuum arms.

The exact core, the io layer and every method of cdecom's one interface, array-first::

    import cdecom
    scene = cdecom.Scene.from_json("datasets/scenes/teapot.json")
    exact = cdecom.Exact(scene)                          # flat caps by default
    q = scene.arm.random(10000, seed=1)                  # (10000, 9) float64
    hits = exact.collide(q)                              # (10000,) bool, every core

Conventions (README "Conventions"): metres and radians; a configuration of an n-section arm is
a float64 array of shape (3n,) [kappa1, s1, phi1, kappa2, ...], m of them an (m, 3n) array (a
C-contiguous float64 array is used without a copy; other real dtypes are converted, anything
else raises TypeError). The tube radii come from the arm.

Objects: Arm (Arm(radii, ...), Arm.from_json), Mesh (load_mesh, Mesh(vertices, triangles),
tessellate), Scene (Scene.from_json). Queries: Exact (collide, distance; batch forms over all
cores with the GIL released), make_method(spec, caps) -> Method for every --method name.
Plotting: backbone(q, points_per_section), tessellate(q, triangles_per_section, arm).

Errors: bad input raises InputError (a ValueError) with the same one-line message as the cdecom
program (which prints it and exits with status 2); a non-real dtype raises TypeError.

Exact.check_motion(q0, q1) is the certified motion check. Not yet bound: self-collision, which the
core does not have yet.
"""
from ._cdecom import (  # noqa: F401
    Arm,
    Distance,
    DistanceBatch,
    Exact,
    InputError,
    Mesh,
    Method,
    Scene,
    backbone,
    load_mesh,
    make_method,
    tessellate,
)

__all__ = [
    "Arm", "Distance", "DistanceBatch", "Exact", "InputError", "Mesh", "Method", "Scene",
    "backbone", "load_mesh", "make_method", "tessellate",
]
