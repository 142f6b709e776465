#include "cdecom/methods/arm_tessellation.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "cdecom/error.h"
#include "cdecom/kinematics/forward.h"

namespace cdecom {

namespace {
const double kPi = std::acos(-1.0);

// Where the generator writes: appending a new mesh (vertices and triangles), or overwriting the
// vertices of an existing one in the same order (triangles == nullptr).
struct Sink {
  Sink(std::vector<Vec3>& v, std::vector<std::array<int, 3>>* t) : vertices(v), triangles(t) {}
  std::vector<Vec3>& vertices;
  std::vector<std::array<int, 3>>* triangles;
  std::size_t cursor = 0;
  std::vector<TriangleSpan>* spans = nullptr;  // when asked: each new triangle's span is `at`
  TriangleSpan at;

  int put(const Vec3& p) {
    if (triangles) {
      vertices.push_back(p);
    } else {
      if (cursor >= vertices.size()) throw std::logic_error("update_tessellation: mesh smaller than its layout");
      vertices[cursor] = p;
    }
    return static_cast<int>(cursor++);
  }
  void triangle(int a, int b, int c) {
    if (triangles) triangles->push_back({a, b, c});
    if (spans) spans->push_back(at);
  }
};

// Ring of `m` vertices of radius r around the backbone in frame F (x, y span the normal disc),
// starting at angle `offset` so rings of consecutive sections line up.
int add_ring(Sink& out, const Frame& F, double r, int m, double offset) {
  int first = -1;
  for (int k = 0; k < m; ++k) {
    const double a = offset + 2 * kPi * k / m;
    const int v = out.put(F.translation() + r * (std::cos(a) * F.linear().col(0) + std::sin(a) * F.linear().col(1)));
    if (k == 0) first = v;
  }
  return first;
}

// Quads between two rings of m vertices, outward when ring b follows ring a along the tangent.
void connect(Sink& out, int a, int b, int m) {
  for (int k = 0; k < m; ++k) {
    const int k1 = (k + 1) % m;
    out.triangle(a + k, a + k1, b + k1);
    out.triangle(a + k, b + k1, b + k);
  }
}

// Fan from a ring to a point; `forward` when the point lies ahead of the ring along the tangent.
void fan(Sink& out, int ring, int m, const Vec3& apex, bool forward) {
  const int c = out.put(apex);
  for (int k = 0; k < m; ++k) {
    const int k1 = (k + 1) % m;
    if (forward)
      out.triangle(c, ring + k, ring + k1);
    else
      out.triangle(c, ring + k1, ring + k);
  }
}

// Hemisphere of radius w at frame F (centre F.translation()), bulging along `sign`·z, from the
// equator ring `ring` (angle offset `offset`) to a pole; `bands` latitude bands.
void hemisphere(Sink& out, const Frame& F, double w, int m, double offset, int ring, int bands, double sign) {
  int prev = ring;
  for (int b = 1; b < bands; ++b) {
    const double lat = 0.5 * kPi * b / bands;
    Frame G = F;
    G.translation() = F.translation() + sign * w * std::sin(lat) * F.linear().col(2);
    const int next = add_ring(out, G, w * std::cos(lat), m, offset);
    if (sign > 0)
      connect(out, prev, next, m);
    else
      connect(out, next, prev, m);
    prev = next;
  }
  fan(out, prev, m, F.translation() + sign * w * F.linear().col(2), sign > 0);
}

void check_layout(const Arm& arm, const TessellationLayout& l) {
  if (arm.sections.size() != l.rings.size())
    throw InputError("tessellation: the configuration has " + std::to_string(arm.sections.size()) +
                     " sections, the arm's layout " + std::to_string(l.rings.size()));
  for (std::size_t i = 0; i < arm.sections.size(); ++i)
    if (arm.sections[i].w != l.radii[i])
      throw InputError("tessellation: section " + std::to_string(i + 1) + " has radius " +
                       std::to_string(arm.sections[i].w) + ", the arm's layout " + std::to_string(l.radii[i]));
}

// The one generator behind tessellate_arm and update_tessellation: the same vertices in the same
// order, triangles only when making a new mesh.
void generate(const Arm& arm, const TessellationLayout& layout, Sink& out) {
  validate_arm(arm, layout.caps);
  check_layout(arm, layout);
  const int m = layout.segments;
  const ArmFrames frames = forward_kinematics(arm);
  double offset = 0;  // keeps ring k of every section on the same world direction at a joint
  int previous_end = -1;
  for (std::size_t i = 0; i < arm.sections.size(); ++i) {
    const Section& sec = arm.sections[i];
    offset -= sec.phi;
    const int rings = layout.rings[i];
    const Frame& F = frames.start[i];
    const int section = static_cast<int>(i);
    out.at = {section, 0, 0};
    int ring;
    if (layout.caps == CapModel::flat && previous_end >= 0 && arm.sections[i - 1].w == sec.w) {
      ring = previous_end;  // same radius: the previous section's end ring is this one's start
    } else {
      ring = add_ring(out, F, sec.w, m, offset);
      if (layout.caps == CapModel::round) {
        hemisphere(out, F, sec.w, m, offset, ring, layout.cap_bands, -1.0);
      } else if (previous_end < 0) {
        fan(out, ring, m, F.translation(), false);  // base disc
      } else {
        // Radius step: the annulus in H_{i−1} belongs to the larger cap (design note §2 "Joints").
        // From the previous ring to this one it faces +z when the previous section is the larger
        // one and −z otherwise, which is outward in both cases.
        if (arm.sections[i - 1].w > sec.w) out.at = {section - 1, 1, 1};
        connect(out, previous_end, ring, m);
        out.at = {section, 0, 0};
      }
    }
    for (int j = 1; j <= rings; ++j) {
      const Frame G = F * arc_transform(sec.kappa, sec.s * j / rings);
      out.at = {section, double(j - 1) / rings, double(j) / rings};
      const int next = add_ring(out, G, sec.w, m, offset);
      connect(out, ring, next, m);
      ring = next;
    }
    out.at = {section, 1, 1};
    if (layout.caps == CapModel::round) {
      hemisphere(out, frames.tip[i], sec.w, m, offset, ring, layout.cap_bands, 1.0);
    } else if (i + 1 == arm.sections.size()) {
      fan(out, ring, m, frames.tip[i].translation(), true);  // tip disc
    }
    previous_end = ring;
  }
}

TessellationLayout make_layout(const std::vector<double>& radii, const std::vector<double>& lengths, CapModel caps,
                               int n) {
  if (n < 24)
    throw InputError("tessellation: " + std::to_string(n) + " triangles per section is too few to form a tube (need >= 24)");
  TessellationLayout l;
  l.caps = caps;
  l.radii = radii;
  // Square cells on section 1 at length L₁: 2·m·rings = n and L₁/rings = 2πw/m  ⇒  m = √(n π w / L₁).
  l.segments = std::max(6, static_cast<int>(std::lround(std::sqrt(n * kPi * radii[0] / lengths[0]))));
  const int rings1 = std::max(2, static_cast<int>(std::lround(n / (2.0 * l.segments))));
  for (double L : lengths) l.rings.push_back(std::max(2, static_cast<int>(std::lround(rings1 * L / lengths[0]))));
  l.cap_bands = std::max(2, l.segments / 4);
  return l;
}

}  // namespace

TessellationLayout tessellation_layout(const ArmDescription& arm, CapModel caps, int n) {
  if (arm.sections.empty()) throw InputError("tessellation: the arm has no sections");
  std::vector<double> radii, lengths;
  for (std::size_t i = 0; i < arm.sections.size(); ++i) {
    const SectionShape& s = arm.sections[i];
    if (!(s.radius > 0) || !s.length_max || !(*s.length_max > 0))
      throw InputError("tessellation: sections[" + std::to_string(i) + "] needs a radius and a length_max > 0");
    radii.push_back(s.radius);
    lengths.push_back(*s.length_max);
  }
  return make_layout(radii, lengths, caps, n);
}

TessellationLayout tessellation_layout(const Arm& arm, CapModel caps, int n) {
  validate_arm(arm, caps);
  std::vector<double> radii, lengths;
  for (const Section& s : arm.sections) {
    radii.push_back(s.w);
    lengths.push_back(s.s);
  }
  return make_layout(radii, lengths, caps, n);
}

TriangleMesh tessellate_arm(const Arm& arm, const TessellationLayout& layout) {
  TriangleMesh mesh;
  Sink out{mesh.vertices, &mesh.triangles};
  generate(arm, layout, out);
  return mesh;
}

void update_tessellation(const Arm& arm, const TessellationLayout& layout, std::vector<Vec3>& vertices) {
  Sink out{vertices, nullptr};
  generate(arm, layout, out);
  if (out.cursor != vertices.size()) throw std::logic_error("update_tessellation: mesh larger than its layout");
}

std::vector<TriangleSpan> tessellation_spans(const TessellationLayout& layout) {
  // The spans depend on the layout only: any valid configuration of it gives them (a straight arm).
  Arm straight;
  for (double w : layout.radii) straight.sections.push_back(Section{0, 1, 0, w});
  TriangleMesh mesh;
  std::vector<TriangleSpan> spans;
  Sink out{mesh.vertices, &mesh.triangles};
  out.spans = &spans;
  generate(straight, layout, out);
  return spans;
}

TriangleMesh tessellate_arm(const Arm& arm, CapModel caps, int n) {
  return tessellate_arm(arm, tessellation_layout(arm, caps, n));
}

void TessellatedArm::set_description(const ArmDescription& arm) {
  // An arm given without length ranges (they are optional) leaves the layout to the first configuration.
  has_layout_ = false;
  for (const SectionShape& s : arm.sections)
    if (!s.length_max) return;
  layout_ = tessellation_layout(arm, caps_, n_);
  has_layout_ = true;
}

void TessellatedArm::ensure_layout(const Arm& arm) {
  if (has_layout_) return;
  layout_ = tessellation_layout(arm, caps_, n_);
  has_layout_ = true;
}

TriangleMesh TessellatedArm::tessellate(const Arm& arm) {
  ensure_layout(arm);
  return tessellate_arm(arm, layout_);
}

void TessellatedArm::move(const Arm& arm, std::vector<Vec3>& vertices) {
  ensure_layout(arm);
  update_tessellation(arm, layout_, vertices);
}

}  // namespace cdecom
