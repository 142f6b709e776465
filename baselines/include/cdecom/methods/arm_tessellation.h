#pragma once
// The arm as a triangle mesh, for the mesh-based baselines (fcl-mesh, bullet-gimpact, ode-opcode)
// and the point-cloud baseline. A new mesh is built for every configuration: the arm deforms, so
// no mesh can be reused (the paper's point, and what the harness times).
//
// Vertices lie on the exact surface (rings of the normal discs), so the tessellation is
// vertex-inscribed: mostly thinner than the true tube, by w(1 − cos(π/m)) around and the chord
// sagitta along; but on the inside of a bend its faces bulge outside the true surface by up to
// (1 − |κ|w)·h(κ, Δ), h the sagitta of a ring spacing Δ (baselines/README.md gives the bounds). Every section uses the same number of segments
// around, and each ring is rotated by the joint angles φ so rings meet vertex to vertex at a
// joint: no cracks. Flat caps: one closed, outward-oriented surface (tubes, the annulus of a radius
// step at a joint, end discs). Round caps: one closed component per section (tube plus hemispheres
// at both ends), overlapping inside the solid at joints.
#include <cstddef>

#include "cdecom/arm.h"
#include "cdecom/mesh/triangle_mesh.h"

namespace cdecom {

struct TessellationLayout {
  int segments = 0;          // around the tube (same for every section)
  int rings_per_section = 0; // along section 1; the others scale with their length
};

// Chooses segments and rings so that a section of the first section's length and radius gets about
// `triangles_per_section` roughly square triangles on its tube. Throws InputError when the
// resolution is too small to form a tube (fewer than 24 triangles per section).
TessellationLayout tessellation_layout(const Arm& arm, int triangles_per_section);

// Tessellates the arm (validated: InputError on bad values). Deterministic.
TriangleMesh tessellate_arm(const Arm& arm, CapModel caps, int triangles_per_section);

}  // namespace cdecom
