#!/usr/bin/env bash
# cmake --install puts the package under <prefix>/lib/python3/dist-packages; /usr/bin/python3 imports
# it from there (not from the build tree) and answers a query.
set -euo pipefail
build=$1 source=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" >/dev/null
cd "$work"
PYTHONPATH="$work/prefix/lib/python3/dist-packages" /usr/bin/python3 - "$work/prefix" "$source" <<'PY'
import sys
import cdecom
prefix, source = sys.argv[1], sys.argv[2]
assert cdecom.__file__.startswith(prefix), cdecom.__file__
scene = cdecom.Scene.from_json(source + "/datasets/scenes/sphere.json")
hits = cdecom.Exact(scene).collide(scene.arm.random(50, seed=1))
assert hits.shape == (50,) and 0 < hits.sum() < 50, hits.sum()
print("installed cdecom imports from", cdecom.__file__)
PY
