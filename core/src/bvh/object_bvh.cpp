// Object AABB tree (design note §4.5 "Mesh"): built once, never refitted, so its build may search
// for good splits. Binned surface-area splits (SAH) give boxes that overlap less than median
// splits, so fewer nodes come near the arm: teapot distance median 9.3 -> 6.0 us (bench_exact).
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
    for (int k = begin; k < end; ++k) extend_by_triangle(order[k], lo, hi);
  }

  // From this depth down the median split alone, so the depth stays below 32 + log2(n) (the
  // traversals' fixed stacks) whatever the mesh.
  static constexpr int kSahDepth = 32;
  static constexpr int kBins = 16;

  static double half_area(const Vec3& lo, const Vec3& hi) {
    const Vec3 d = (hi - lo).cwiseMax(0.0);  // 0 for an empty box (lo = +inf, hi = −inf)
    return d.x() * d.y() + d.y() * d.z() + d.z() * d.x();
  }
  // The bin of a centroid coordinate over [lo, lo + ext), ext > 0 (NaN goes to the last bin).
  static int bin_of(double c, double lo, double ext) {
    const double f = kBins * (c - lo) / ext;
    return f < kBins - 1 ? (f >= 1 ? static_cast<int>(f) : 0) : kBins - 1;
  }
  void extend_by_triangle(int t, Vec3& lo, Vec3& hi) const {
    for (int c : mesh.triangles[t]) lo = lo.cwiseMin(mesh.vertices[c]), hi = hi.cwiseMax(mesh.vertices[c]);
  }

  // The split of [begin, end) between centroid bins, over the three axes, that minimises
  // area(left)·n_left + area(right)·n_right; order partitioned stably there (deterministic on
  // every library). False when every centroid falls in one bin: the median split then.
  bool sah_split(int begin, int end, const Vec3& clo, const Vec3& chi, int& mid) {
    const Vec3 empty_lo = Vec3::Constant(std::numeric_limits<double>::infinity()), empty_hi = -empty_lo;
    double best = std::numeric_limits<double>::infinity();
    int best_axis = -1, best_bin = 0;
    for (int axis = 0; axis < 3; ++axis) {
      const double ext = chi[axis] - clo[axis];
      if (!(ext > 0)) continue;
      Vec3 blo[kBins], bhi[kBins];
      int count[kBins] = {};
      for (int i = 0; i < kBins; ++i) blo[i] = empty_lo, bhi[i] = empty_hi;
      for (int k = begin; k < end; ++k) {
        const int t = order[k], i = bin_of(centroid[t][axis], clo[axis], ext);
        ++count[i];
        extend_by_triangle(t, blo[i], bhi[i]);
      }
      double right_area[kBins];
      int right_count[kBins];
      Vec3 lo = empty_lo, hi = empty_hi;
      for (int i = kBins - 1, n = 0; i > 0; --i) {
        lo = lo.cwiseMin(blo[i]), hi = hi.cwiseMax(bhi[i]), n += count[i];
        right_area[i] = half_area(lo, hi), right_count[i] = n;
      }
      lo = empty_lo, hi = empty_hi;
      for (int i = 0, n = 0; i + 1 < kBins; ++i) {
        lo = lo.cwiseMin(blo[i]), hi = hi.cwiseMax(bhi[i]), n += count[i];
        if (n == 0 || right_count[i + 1] == 0) continue;
        const double cost = half_area(lo, hi) * n + right_area[i + 1] * right_count[i + 1];
        if (cost < best) best = cost, best_axis = axis, best_bin = i;
      }
    }
    if (best_axis < 0) return false;
    const double ext = chi[best_axis] - clo[best_axis];
    const auto it = std::stable_partition(order.begin() + begin, order.begin() + end, [&](int t) {
      return bin_of(centroid[t][best_axis], clo[best_axis], ext) <= best_bin;
    });
    mid = static_cast<int>(it - order.begin());
    return mid > begin && mid < end;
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
    int mid;
    if (depth >= kSahDepth || !sah_split(begin, end, clo, chi, mid)) {
      mid = begin + (end - begin) / 2;
      int axis = 0;
      (chi - clo).maxCoeff(&axis);
      // Ties broken by index so the tree does not depend on the library's nth_element.
      std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end, [&](int a, int b) {
        const double ca = centroid[a][axis], cb = centroid[b][axis];
        return ca < cb || (ca == cb && a < b);
      });
    }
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
