#include "triangulate_polygon.h"

#include <cmath>

namespace cdecom {

namespace {

struct P2 {
  double u, v;
};

double cross2(const P2& a, const P2& b, const P2& c) { return (b.u - a.u) * (c.v - a.v) - (b.v - a.v) * (c.u - a.u); }

// p inside or on the triangle abc (counter-clockwise).
bool in_triangle(const P2& p, const P2& a, const P2& b, const P2& c) {
  return cross2(a, b, p) >= 0 && cross2(b, c, p) >= 0 && cross2(c, a, p) >= 0;
}

}  // namespace

void triangulate_polygon(const std::vector<Vec3>& points, const std::vector<int>& polygon,
                         std::vector<std::array<int, 3>>& out) {
  const int n = static_cast<int>(polygon.size());
  if (n < 3) return;
  auto fan = [&](const std::vector<int>& ring) {
    for (std::size_t i = 1; i + 1 < ring.size(); ++i) out.push_back({ring[0], ring[i], ring[i + 1]});
  };
  if (n == 3) {
    out.push_back({polygon[0], polygon[1], polygon[2]});
    return;
  }
  // Newell's normal: the best-fit plane of a possibly slightly non-planar polygon.
  Vec3 normal = Vec3::Zero();
  for (int i = 0; i < n; ++i) {
    const Vec3& a = points[polygon[i]];
    const Vec3& b = points[polygon[(i + 1) % n]];
    normal += Vec3((a.y() - b.y()) * (a.z() + b.z()), (a.z() - b.z()) * (a.x() + b.x()), (a.x() - b.x()) * (a.y() + b.y()));
  }
  if (!normal.allFinite() || normal.isZero(0)) {
    fan(polygon);
    return;
  }
  int axis = 0;
  normal.cwiseAbs().maxCoeff(&axis);
  const int iu = (axis + 1) % 3, iv = (axis + 2) % 3;
  const bool flip = normal[axis] < 0;  // project so that the polygon runs counter-clockwise
  std::vector<P2> q(n);
  for (int i = 0; i < n; ++i) {
    const Vec3& p = points[polygon[i]];
    q[i] = flip ? P2{p[iv], p[iu]} : P2{p[iu], p[iv]};
  }
  std::vector<int> prev(n), next(n);
  for (int i = 0; i < n; ++i) {
    prev[i] = (i + n - 1) % n;
    next[i] = (i + 1) % n;
  }
  auto is_ear = [&](int i) {
    const int a = prev[i], c = next[i];
    if (cross2(q[a], q[i], q[c]) <= 0) return false;  // reflex or flat corner
    for (int j = next[c]; j != a; j = next[j]) {
      const P2& p = q[j];
      const bool shared = (p.u == q[a].u && p.v == q[a].v) || (p.u == q[i].u && p.v == q[i].v) ||
                          (p.u == q[c].u && p.v == q[c].v);
      if (!shared && in_triangle(p, q[a], q[i], q[c])) return false;
    }
    return true;
  };
  int remaining = n, i = 0, misses = 0;
  while (remaining > 3) {
    if (misses > remaining) {  // a full lap without an ear: self-intersecting, fan what is left
      std::vector<int> ring;
      for (int k = 0, j = i; k < remaining; ++k, j = next[j]) ring.push_back(polygon[j]);
      fan(ring);
      return;
    }
    if (is_ear(i)) {
      out.push_back({polygon[prev[i]], polygon[i], polygon[next[i]]});
      next[prev[i]] = next[i];
      prev[next[i]] = prev[i];
      i = next[i];
      --remaining;
      misses = 0;
    } else {
      i = next[i];
      ++misses;
    }
  }
  out.push_back({polygon[prev[i]], polygon[i], polygon[next[i]]});
}

}  // namespace cdecom
