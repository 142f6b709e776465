#pragma once
// The arm as a triangle mesh, for the mesh-based baselines (fcl-mesh, bullet-gimpact, ode-opcode).
//
// The topology (segments around, rings along each section, caps) is fixed per arm and resolution
// by a TessellationLayout, chosen from the sections' length ranges, never from one configuration:
// every configuration of the arm then has the same vertex and triangle arrays, only the vertex
// positions move, and a library that refits its hierarchy can do so (update_tessellation). The
// paper's protocol (a new mesh and a new hierarchy per configuration) uses the same layout, so
// rebuild and refit see the same mesh and give the same verdicts.
//
// Vertices lie on the exact surface (rings of the normal discs), so the tessellation is
// vertex-inscribed: mostly thinner than the true tube, by w(1 − cos(π/m)) around and the chord
// sagitta along; but on the inside of a bend its faces bulge outside the true surface by up to
// (1 − |κ|w)·h(κ, Δ), h the sagitta of a ring spacing Δ (baselines/README.md gives the bounds).
// Every section uses the same number of segments around, and each ring is rotated by the joint
// angles φ so rings meet vertex to vertex at a joint: no cracks. Flat caps: one closed,
// outward-oriented surface (tubes, the annulus of a radius step at a joint, end discs). Round
// caps: one closed component per section (tube plus hemispheres at both ends), overlapping inside
// the solid at joints.
#include <cstddef>
#include <vector>

#include "cdecom/arm.h"
#include "cdecom/io/arm_description.h"
#include "cdecom/mesh/triangle_mesh.h"

namespace cdecom {

struct TessellationLayout {
  CapModel caps = CapModel::flat;
  int segments = 0;          // around the tube (same for every section)
  std::vector<int> rings;    // ring intervals along each section
  std::vector<double> radii; // the sections' radii w (a configuration must have these)
  int cap_bands = 0;         // latitude bands of each hemisphere (round caps)
};

// The layout of N triangles per section for an arm: m = √(N π w₁ / L₁) segments around and
// N/(2m) rings along section 1 at its longest length L₁ = length_max (square cells there), and
// rings ∝ length_max on the other sections, so the ring spacing never exceeds section 1's longest.
// Throws InputError when the resolution is too small to form a tube (fewer than 24 triangles per
// section) or a section has no radius or no length_max.
TessellationLayout tessellation_layout(const ArmDescription& arm, CapModel caps, int triangles_per_section);

// The same rule with this configuration's lengths standing for length_max (for an arm given
// without ranges: the methods then fix the layout from the first configuration they see).
TessellationLayout tessellation_layout(const Arm& arm, CapModel caps, int triangles_per_section);

// Tessellates a configuration with a layout (validated: InputError on bad values, or radii other
// than the layout's). Deterministic; the triangles depend on the layout only.
TriangleMesh tessellate_arm(const Arm& arm, const TessellationLayout& layout);

// Moves `vertices` (of a mesh made by tessellate_arm with this layout) to the configuration, in
// place, in the same order; the triangles stay valid. Same validation as tessellate_arm.
void update_tessellation(const Arm& arm, const TessellationLayout& layout, std::vector<Vec3>& vertices);

// Where each triangle of a layout's mesh lies along the arm, in tessellate_arm's triangle order:
// its section and the span of its rings as fractions of the section's length (the same for every
// configuration). Caps and joint annuli sit at their end: [0, 0] or [1, 1]. For self-collision,
// whose rule names arc-length parts of each section (query/self_collision.h).
struct TriangleSpan {
  int section = 0;
  double lo = 0, hi = 0;
};
std::vector<TriangleSpan> tessellation_spans(const TessellationLayout& layout);

// tessellate_arm with the layout from this configuration's own lengths (for tests and renders).
TriangleMesh tessellate_arm(const Arm& arm, CapModel caps, int triangles_per_section);

// How a tessellated method follows the arm: a new mesh and a new hierarchy per configuration (the
// paper's protocol, ":rebuild", the default) or the same mesh moved in place and its hierarchy
// refit (":refit", where the library refits correctly: baselines/README.md).
enum class HierarchyUpdate { rebuild, refit };

// What the tessellated methods share: a layout fixed once per arm (from prepare_arm's
// description, or else from the first configuration), new meshes and in-place moves with it.
class TessellatedArm {
 public:
  TessellatedArm(CapModel caps, int triangles_per_section) : caps_(caps), n_(triangles_per_section) {}
  // Fixes the layout from the ranges; an arm without length_max on every section leaves it to the
  // first configuration.
  void set_description(const ArmDescription& arm);
  // A new mesh of the configuration.
  TriangleMesh tessellate(const Arm& arm);
  // The vertices of a mesh made by tessellate() moved to the configuration. On InputError
  // (validated before anything is written) the vertices are unchanged.
  void move(const Arm& arm, std::vector<Vec3>& vertices);
  // The same for vertices a library's hierarchy reads in place: on an error `drop` discards that
  // hierarchy first, so an invalid arm never leaves the last configuration's answers.
  template <typename Drop>
  void move(const Arm& arm, std::vector<Vec3>& vertices, Drop drop) {
    try {
      move(arm, vertices);
    } catch (...) {
      drop();
      throw;
    }
  }
  bool has_layout() const { return has_layout_; }
  const TessellationLayout& layout() const { return layout_; }

 private:
  void ensure_layout(const Arm& arm);
  CapModel caps_;
  int n_;
  bool has_layout_ = false;
  TessellationLayout layout_;
};

}  // namespace cdecom
