#include "cdecom/mesh/procedural.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "cdecom/error.h"

namespace cdecom {

namespace {
void require(bool ok, const std::string& what) {
  if (!ok) throw InputError(what);
}
}  // namespace

void append(TriangleMesh& a, const TriangleMesh& b) {
  const int off = static_cast<int>(a.vertices.size());
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (const auto& t : b.triangles) a.triangles.push_back({t[0] + off, t[1] + off, t[2] + off});
}

TriangleMesh make_box(const Vec3& lo, const Vec3& hi) {
  require(lo.allFinite() && hi.allFinite() && (hi.array() > lo.array()).all(),
          "box: corners must be finite with hi > lo on every axis");
  TriangleMesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  // Two triangles per face, counter-clockwise seen from outside.
  m.triangles = {{0, 2, 3}, {0, 3, 1},   // z = lo
                 {4, 5, 7}, {4, 7, 6},   // z = hi
                 {0, 1, 5}, {0, 5, 4},   // y = lo
                 {2, 6, 7}, {2, 7, 3},   // y = hi
                 {0, 4, 6}, {0, 6, 2},   // x = lo
                 {1, 3, 7}, {1, 7, 5}};  // x = hi
  return m;
}

TriangleMesh make_sphere(const Vec3& centre, double radius, int slices, int stacks) {
  require(centre.allFinite() && std::isfinite(radius) && radius > 0, "sphere: radius must be finite and > 0");
  require(slices >= 3 && stacks >= 2, "sphere: needs slices >= 3 and stacks >= 2");
  TriangleMesh m;
  const double pi = std::acos(-1.0);
  m.vertices.push_back(centre + Vec3(0, 0, -radius));  // south pole, index 0
  for (int i = 1; i < stacks; ++i) {
    const double polar = pi * i / stacks;  // from the south pole
    for (int j = 0; j < slices; ++j) {
      const double az = 2 * pi * j / slices;
      m.vertices.push_back(centre + radius * Vec3(std::sin(polar) * std::cos(az),
                                                  std::sin(polar) * std::sin(az), -std::cos(polar)));
    }
  }
  const int north = static_cast<int>(m.vertices.size());
  m.vertices.push_back(centre + Vec3(0, 0, radius));
  auto ring = [&](int i, int j) { return 1 + (i - 1) * slices + (j % slices); };
  for (int j = 0; j < slices; ++j) m.triangles.push_back({0, ring(1, j + 1), ring(1, j)});
  for (int i = 1; i + 1 < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      m.triangles.push_back({ring(i, j), ring(i, j + 1), ring(i + 1, j + 1)});
      m.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i + 1, j)});
    }
  for (int j = 0; j < slices; ++j) m.triangles.push_back({north, ring(stacks - 1, j), ring(stacks - 1, j + 1)});
  return m;
}

TriangleMesh make_sphere_with_triangles(const Vec3& centre, double radius, int triangles) {
  require(triangles >= 12, "sphere: needs at least 12 triangles");
  // 2 * slices * (stacks - 1) with slices = 2 stacks  =>  4 stacks^2 - 4 stacks = triangles.
  const int stacks = std::max(2, static_cast<int>(std::lround(0.5 + 0.5 * std::sqrt(1.0 + triangles))));
  return make_sphere(centre, radius, 2 * stacks, stacks);
}

TriangleMesh make_cylinder(const Vec3& base_centre, double radius, double height, int segments) {
  require(base_centre.allFinite() && std::isfinite(radius) && radius > 0 && std::isfinite(height) && height > 0,
          "cylinder: radius and height must be finite and > 0");
  require(segments >= 3, "cylinder: needs at least 3 segments");
  TriangleMesh m;
  const double pi = std::acos(-1.0);
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < segments; ++j) {
      const double az = 2 * pi * j / segments;
      m.vertices.push_back(base_centre + Vec3(radius * std::cos(az), radius * std::sin(az), k * height));
    }
  const int bottom = static_cast<int>(m.vertices.size());
  m.vertices.push_back(base_centre);
  m.vertices.push_back(base_centre + Vec3(0, 0, height));
  const int top = bottom + 1;
  for (int j = 0; j < segments; ++j) {
    const int a = j, b = (j + 1) % segments, c = segments + j, d = segments + (j + 1) % segments;
    m.triangles.push_back({a, b, d});
    m.triangles.push_back({a, d, c});
    m.triangles.push_back({bottom, b, a});
    m.triangles.push_back({top, c, d});
  }
  return m;
}

TriangleMesh make_box_clutter(const Vec3& lo, const Vec3& hi, int count, std::uint64_t seed) {
  require(count >= 1, "clutter: needs at least one box");
  require(lo.allFinite() && hi.allFinite() && (hi.array() > lo.array()).all(), "clutter: region must have hi > lo");
  const int per_axis = static_cast<int>(std::ceil(std::cbrt(static_cast<double>(count))));
  const Vec3 cell = (hi - lo) / per_axis;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> size(0.3, 0.8), offset(0.0, 1.0);
  TriangleMesh m;
  for (int n = 0; n < count; ++n) {
    const Vec3 corner = lo + Vec3(n % per_axis, (n / per_axis) % per_axis, n / (per_axis * per_axis))
                                 .cwiseProduct(cell);
    Vec3 extent, start;
    for (int k = 0; k < 3; ++k) {
      extent[k] = size(rng) * cell[k];
      start[k] = corner[k] + offset(rng) * (cell[k] - extent[k]) * 0.9 + 0.05 * (cell[k] - extent[k]);
    }
    append(m, make_box(start, start + extent));
  }
  return m;
}

}  // namespace cdecom
