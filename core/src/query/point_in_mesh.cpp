// Point-in-closed-mesh (design note §5): ray parity with an explicit ambiguity test, and the
// winding number as the robust fallback.
#include "cdecom/query/point_in_mesh.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace cdecom {
namespace {

// Solid angle of triangle (a, b, c) seen from p, in (−2π, 2π).
double solid_angle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ra = a - p, rb = b - p, rc = c - p;
  const double la = ra.norm(), lb = rb.norm(), lc = rc.norm();
  const double num = ra.dot(rb.cross(rc));
  const double den = la * lb * lc + ra.dot(rb) * lc + rb.dot(rc) * la + rc.dot(ra) * lb;
  return 2 * std::atan2(num, den);
}

double winding_of_corners(const Vec3& p, const ObjectBVH& bvh) {
  double sum = 0;
  for (std::size_t k = 0; k < bvh.triangle_count(); ++k) {
    const Vec3* v = bvh.corners(k);
    sum += solid_angle(p, v[0], v[1], v[2]);
  }
  return sum / (4 * std::acos(-1.0));
}

// Fixed directions with no zero component (the slab test divides by them); the near-diagonal one
// is last because it aims at the corners of boxes centred on the query point.
const Vec3 kRays[] = {
    Vec3(0.8137976813493738, 0.4694715627858908, 0.3420201433256687).normalized(),
    Vec3(-0.2721655269759087, 0.6804138174397717, -0.6804138174397717).normalized(),
    Vec3(0.1305261922200516, -0.9238795325112867, 0.3599976270718003).normalized(),
    Vec3(-0.7071067811865476, -0.3826834323650898, 0.5946035575013605).normalized(),
    Vec3(0.3090169943749474, 0.2079116908177593, -0.9280226089209150).normalized(),
    Vec3(0.5773502691896258, 0.5773502691896257, 0.5773502691896259).normalized(),
};

enum class Hit { none, crossing, ambiguous };

// Does the ray p + t d, t > 0, cross the triangle? Plücker signs of the three edges decide;
// any sign within rounding of 0, or p within rounding of the plane, makes it ambiguous.
Hit ray_triangle(const Vec3& p, const Vec3& d, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ra = a - p, rb = b - p, rc = c - p;
  const double s0 = d.dot(ra.cross(rb)), s1 = d.dot(rb.cross(rc)), s2 = d.dot(rc.cross(ra));
  const double tol = 1e-10;
  const double e0 = tol * ra.norm() * rb.norm(), e1 = tol * rb.norm() * rc.norm(), e2 = tol * rc.norm() * ra.norm();
  const bool pos = s0 > e0 && s1 > e1 && s2 > e2, neg = s0 < -e0 && s1 < -e1 && s2 < -e2;
  if (!pos && !neg) {
    // Clearly separated by one edge: no crossing. Otherwise the line grazes an edge or vertex.
    if ((s0 > e0 || s1 > e1 || s2 > e2) && (s0 < -e0 || s1 < -e1 || s2 < -e2)) return Hit::none;
    return Hit::ambiguous;
  }
  // The line crosses the interior; the sign of t is that of (a−p)·n / (d·n).
  const Vec3 n = (b - a).cross(c - a);
  const double h = ra.dot(n), dn = d.dot(n);
  if (std::abs(h) <= tol * ra.norm() * n.norm()) return Hit::ambiguous;
  return (h > 0) == (dn > 0) ? Hit::crossing : Hit::none;
}

// Slab test of the ray against a box padded by a relative margin (so grazing boxes are entered).
bool ray_box(const Vec3& p, const Vec3& inv, const Vec3& lo, const Vec3& hi) {
  double t0 = 0, t1 = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    const double pad = 1e-9 * (std::abs(lo[k]) + std::abs(hi[k]) + (hi[k] - lo[k])) + 1e-300;
    double ta = (lo[k] - pad - p[k]) * inv[k], tb = (hi[k] + pad - p[k]) * inv[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

double winding_number(const Vec3& p, const TriangleMesh& mesh) {
  double sum = 0;
  for (const auto& t : mesh.triangles)
    sum += solid_angle(p, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
  return sum / (4 * std::acos(-1.0));
}

bool point_in_closed_mesh(const Vec3& p, const TriangleMesh& mesh) {
  return std::abs(winding_number(p, mesh)) >= 0.5;
}

bool point_in_closed_mesh(const Vec3& p, const ObjectBVH& bvh) {
  if (bvh.empty()) return false;
  const auto& nodes = bvh.nodes();
  // Outside the root box means outside the solid.
  for (int k = 0; k < 3; ++k)
    if (p[k] < nodes[0].lo[k] || p[k] > nodes[0].hi[k]) return false;
  int stack[128];
  for (const Vec3& d : kRays) {
    const Vec3 inv = d.cwiseInverse();
    bool ambiguous = false;
    int crossings = 0, top = 0;
    stack[top++] = 0;
    while (top > 0 && !ambiguous) {
      const ObjectBVH::Node& node = nodes[stack[--top]];
      if (!ray_box(p, inv, node.lo, node.hi)) continue;
      if (!node.leaf()) {
        stack[top++] = node.first;
        stack[top++] = node.first + 1;
        continue;
      }
      for (int k = node.first; k < node.first + node.count; ++k) {
        const Vec3* v = bvh.corners(static_cast<std::size_t>(k));
        const Hit h = ray_triangle(p, d, v[0], v[1], v[2]);
        if (h == Hit::ambiguous) {
          ambiguous = true;
          break;
        }
        crossings += h == Hit::crossing;
      }
    }
    if (!ambiguous) return crossings % 2 == 1;
  }
  return std::abs(winding_of_corners(p, bvh)) >= 0.5;
}

}  // namespace cdecom
