// Object AABB tree (design note §4.5 "Mesh"): built once, never refitted, so a plain median
// split is enough; the arm side carries the per-configuration work.
#include "cdecom/bvh/object_bvh.h"

#include <algorithm>
#include <limits>
#include <numeric>

namespace cdecom {
namespace {

struct Builder {
  const TriangleMesh& mesh;
  int leaf_size;
  std::vector<Vec3> centroid;
  std::vector<int> order;
  std::vector<ObjectBVH::Node>& nodes;
  int max_depth = 0;

  void box_of(int begin, int end, Vec3& lo, Vec3& hi) const {
    lo = Vec3::Constant(std::numeric_limits<double>::infinity());
    hi = -lo;
    for (int k = begin; k < end; ++k)
      for (int c : mesh.triangles[order[k]]) {
        lo = lo.cwiseMin(mesh.vertices[c]);
        hi = hi.cwiseMax(mesh.vertices[c]);
      }
  }

  void build(int node, int begin, int end, int depth) {
    max_depth = std::max(max_depth, depth);
    Vec3 lo, hi;
    box_of(begin, end, lo, hi);
    nodes[node].lo = lo;
    nodes[node].hi = hi;
    if (end - begin <= leaf_size) {
      nodes[node].first = begin;
      nodes[node].count = end - begin;
      return;
    }
    Vec3 clo = Vec3::Constant(std::numeric_limits<double>::infinity()), chi = -clo;
    for (int k = begin; k < end; ++k) {
      clo = clo.cwiseMin(centroid[order[k]]);
      chi = chi.cwiseMax(centroid[order[k]]);
    }
    int axis = 0;
    (chi - clo).maxCoeff(&axis);
    const int mid = begin + (end - begin) / 2;
    // Ties broken by index so the tree does not depend on the library's nth_element.
    std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end, [&](int a, int b) {
      const double ca = centroid[a][axis], cb = centroid[b][axis];
      return ca < cb || (ca == cb && a < b);
    });
    const int left = static_cast<int>(nodes.size());
    nodes.emplace_back();
    nodes.emplace_back();
    nodes[node].first = left;
    nodes[node].count = 0;
    build(left, begin, mid, depth + 1);
    build(left + 1, mid, end, depth + 1);
  }
};

}  // namespace

ObjectBVH::ObjectBVH(const TriangleMesh& mesh, int leaf_size) {
  const int n = static_cast<int>(mesh.triangles.size());
  if (n == 0) return;
  Builder b{mesh, std::max(1, leaf_size), {}, {}, nodes_};
  b.centroid.resize(n);
  for (int t = 0; t < n; ++t) {
    const auto& tri = mesh.triangles[t];
    b.centroid[t] = (mesh.vertices[tri[0]] + mesh.vertices[tri[1]] + mesh.vertices[tri[2]]) / 3.0;
  }
  b.order.resize(n);
  std::iota(b.order.begin(), b.order.end(), 0);
  nodes_.reserve(2 * static_cast<std::size_t>(n));
  nodes_.emplace_back();
  b.build(0, 0, n, 1);
  nodes_.shrink_to_fit();
  depth_ = b.max_depth;
  corners_.reserve(3 * static_cast<std::size_t>(n));
  original_ = b.order;
  axes_.reserve(static_cast<std::size_t>(n));
  for (int t : original_) {
    for (int c : mesh.triangles[t]) corners_.push_back(mesh.vertices[c]);
    const Vec3* v = &corners_[corners_.size() - 3];
    axes_.push_back(triangle_axes(v[0], v[1], v[2]));
  }
}

}  // namespace cdecom
