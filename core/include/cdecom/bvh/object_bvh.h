#pragma once
// Static AABB tree over an object's triangles, built once per object (design note §4.5). Flat
// arrays: nodes in one vector (children of a node are adjacent), triangle corners copied in tree
// order so a leaf's triangles are contiguous in memory.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "cdecom/mesh/triangle_axes.h"
#include "cdecom/mesh/triangle_mesh.h"

namespace cdecom {

class ObjectBVH {
 public:
  struct Node {
    Vec3 lo, hi;        // box of the node's triangle vertices (exact, no padding)
    std::int32_t first;  // leaf: first triangle slot; inner: index of the left child (right = first + 1)
    std::int32_t count;  // leaf: number of triangles (> 0); inner: 0
    bool leaf() const { return count > 0; }
  };

  ObjectBVH() = default;
  // Binned surface-area (SAH) splits of the centroids, median splits where those fail or below
  // depth 32; leaves hold at most leaf_size triangles (8: against 4, boolean medians 3.5 % lower
  // and batch 3 % higher, distance within 1 %, bench_exact on the teapot and the bunnies).
  // Deterministic. An empty mesh gives an empty tree.
  explicit ObjectBVH(const TriangleMesh& mesh, int leaf_size = 8);

  bool empty() const { return nodes_.empty(); }
  const std::vector<Node>& nodes() const { return nodes_; }
  std::size_t triangle_count() const { return original_.size(); }
  // The three corners of the triangle in tree slot k, and its index in the source mesh.
  const Vec3* corners(std::size_t k) const { return &corners_[3 * k]; }
  const TriangleAxes& axes(std::size_t k) const { return axes_[k]; }
  int original_index(std::size_t k) const { return original_[k]; }
  int depth() const { return depth_; }

  std::size_t bytes() const {
    return nodes_.capacity() * sizeof(Node) + corners_.capacity() * sizeof(Vec3) +
           axes_.capacity() * sizeof(TriangleAxes) + original_.capacity() * sizeof(int);
  }

 private:
  std::vector<Node> nodes_;
  std::vector<Vec3> corners_;
  std::vector<TriangleAxes> axes_;  // per slot, like corners_
  std::vector<int> original_;
  int depth_ = 0;
};

// Squared distance from a point to an axis-aligned box (0 inside).
inline double squared_distance_point_box(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  double s = 0;
  for (int k = 0; k < 3; ++k) {
    const double e = p[k] < lo[k] ? lo[k] - p[k] : (p[k] > hi[k] ? p[k] - hi[k] : 0.0);
    s += e * e;
  }
  return s;
}

// Squared distance between two axis-aligned boxes (0 when they overlap).
inline double squared_distance_box_box(const Vec3& alo, const Vec3& ahi, const Vec3& blo, const Vec3& bhi) {
  double s = 0;
  for (int k = 0; k < 3; ++k) {
    const double e = alo[k] > bhi[k] ? alo[k] - bhi[k] : (blo[k] > ahi[k] ? blo[k] - ahi[k] : 0.0);
    s += e * e;
  }
  return s;
}

}  // namespace cdecom
