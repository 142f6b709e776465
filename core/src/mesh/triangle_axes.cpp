#include "cdecom/mesh/triangle_axes.h"

namespace cdecom {

TriangleAxes triangle_axes(const Vec3& a, const Vec3& b, const Vec3& c) {
  TriangleAxes ax;
  const Vec3 n = (b - a).cross(c - a);
  const double len = n.norm();
  if (!(len > 0)) return ax;
  ax.normal = n / len;
  const Vec3 v[3] = {a, b, c};
  for (int k = 0; k < 3; ++k) {
    const Vec3 e = v[(k + 1) % 3] - v[k];
    const double el = e.norm();  // > 0: a zero-length edge gives zero area
    ax.edge_out[k] = e.cross(ax.normal) / el;
  }
  return ax;
}

}  // namespace cdecom
