#pragma once
// Per-triangle axes for lower bounds and fast distances (design note §4.5), computed once per object
// by the object tree.
#include "cdecom/types.h"

namespace cdecom {

// A triangle's axes: its unit normal and the in-plane
// outward unit normals of its edges (edge k runs from corner k to corner k+1). The triangle lies on
// the inner side of each edge line, so a point's signed distance along edge_out[k] from corner k,
// or along ±normal, is a lower bound on its distance to the triangle. All zero for a zero-area
// triangle (then nothing is pruned by them).
struct TriangleAxes {
  Vec3 normal = Vec3::Zero();
  Vec3 edge_out[3] = {Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
};
TriangleAxes triangle_axes(const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace cdecom
