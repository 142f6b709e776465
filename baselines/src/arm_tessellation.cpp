#include "cdecom/methods/arm_tessellation.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "cdecom/error.h"
#include "cdecom/kinematics/forward.h"

namespace cdecom {

namespace {
const double kPi = std::acos(-1.0);

// Ring of `m` vertices of radius r around the backbone in frame F (x, y span the normal disc),
// starting at angle `offset` so rings of consecutive sections line up.
int add_ring(TriangleMesh& mesh, const Frame& F, double r, int m, double offset) {
  const int first = static_cast<int>(mesh.vertices.size());
  for (int k = 0; k < m; ++k) {
    const double a = offset + 2 * kPi * k / m;
    mesh.vertices.push_back(F.translation() + r * (std::cos(a) * F.linear().col(0) + std::sin(a) * F.linear().col(1)));
  }
  return first;
}

// Quads between two rings of m vertices, outward when ring b follows ring a along the tangent.
void connect(TriangleMesh& mesh, int a, int b, int m) {
  for (int k = 0; k < m; ++k) {
    const int k1 = (k + 1) % m;
    mesh.triangles.push_back({a + k, a + k1, b + k1});
    mesh.triangles.push_back({a + k, b + k1, b + k});
  }
}

// Fan from a ring to a point; `forward` when the point lies ahead of the ring along the tangent.
void fan(TriangleMesh& mesh, int ring, int m, const Vec3& apex, bool forward) {
  const int c = static_cast<int>(mesh.vertices.size());
  mesh.vertices.push_back(apex);
  for (int k = 0; k < m; ++k) {
    const int k1 = (k + 1) % m;
    if (forward)
      mesh.triangles.push_back({c, ring + k, ring + k1});
    else
      mesh.triangles.push_back({c, ring + k1, ring + k});
  }
}

// Hemisphere of radius w at frame F (centre F.translation()), bulging along `sign`·z, from the
// equator ring `ring` (angle offset `offset`) to a pole; `bands` latitude bands.
void hemisphere(TriangleMesh& mesh, const Frame& F, double w, int m, double offset, int ring, int bands,
                double sign) {
  int prev = ring;
  for (int b = 1; b < bands; ++b) {
    const double lat = 0.5 * kPi * b / bands;
    Frame G = F;
    G.translation() = F.translation() + sign * w * std::sin(lat) * F.linear().col(2);
    const int next = add_ring(mesh, G, w * std::cos(lat), m, offset);
    if (sign > 0)
      connect(mesh, prev, next, m);
    else
      connect(mesh, next, prev, m);
    prev = next;
  }
  fan(mesh, prev, m, F.translation() + sign * w * F.linear().col(2), sign > 0);
}

}  // namespace

TessellationLayout tessellation_layout(const Arm& arm, int n) {
  if (n < 24) throw InputError("tessellation: " + std::to_string(n) + " triangles per section is too few to form a tube (need >= 24)");
  const Section& s = arm.sections.front();
  // Square cells: 2·m·r = n and s/r = 2πw/m  ⇒  m = sqrt(n π w / s).
  TessellationLayout l;
  l.segments = std::max(6, static_cast<int>(std::lround(std::sqrt(n * kPi * s.w / s.s))));
  l.rings_per_section = std::max(2, static_cast<int>(std::lround(n / (2.0 * l.segments))));
  return l;
}

TriangleMesh tessellate_arm(const Arm& arm, CapModel caps, int n) {
  validate_arm(arm, caps);
  const TessellationLayout layout = tessellation_layout(arm, n);
  const int m = layout.segments;
  const ArmFrames frames = forward_kinematics(arm);
  TriangleMesh mesh;
  double offset = 0;  // keeps ring k of every section on the same world direction at a joint
  int previous_end = -1;
  for (std::size_t i = 0; i < arm.sections.size(); ++i) {
    const Section& sec = arm.sections[i];
    offset -= sec.phi;
    const int rings = std::max(2, static_cast<int>(std::lround(layout.rings_per_section * sec.s / arm.sections[0].s)));
    const Frame& F = frames.start[i];
    int ring = add_ring(mesh, F, sec.w, m, offset);
    if (caps == CapModel::round) {
      hemisphere(mesh, F, sec.w, m, offset, ring, std::max(2, m / 4), -1.0);
    } else if (previous_end < 0) {
      fan(mesh, ring, m, F.translation(), false);  // base disc
    } else if (arm.sections[i - 1].w == sec.w) {
      // Same radius: reuse the previous section's end ring (identical positions up to rounding).
      mesh.vertices.resize(mesh.vertices.size() - m);
      ring = previous_end;
    } else {
      // Radius step: the annulus in H_{i−1} belongs to the larger cap (design note §2 "Joints").
      // From the previous ring to this one it faces +z when the previous section is the larger
      // one and −z otherwise, which is outward in both cases.
      connect(mesh, previous_end, ring, m);
    }
    for (int j = 1; j <= rings; ++j) {
      const Frame G = F * arc_transform(sec.kappa, sec.s * j / rings);
      const int next = add_ring(mesh, G, sec.w, m, offset);
      connect(mesh, ring, next, m);
      ring = next;
    }
    if (caps == CapModel::round) {
      hemisphere(mesh, frames.tip[i], sec.w, m, offset, ring, std::max(2, m / 4), 1.0);
    } else if (i + 1 == arm.sections.size()) {
      fan(mesh, ring, m, frames.tip[i].translation(), true);  // tip disc
    }
    previous_end = ring;
  }
  return mesh;
}

}  // namespace cdecom
