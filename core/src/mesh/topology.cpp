#include "cdecom/mesh/topology.h"

#include <algorithm>
#include <map>
#include <utility>

namespace cdecom {

namespace {
struct LexLess {
  bool operator()(const Vec3& a, const Vec3& b) const {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  }
};
}  // namespace

MeshTopology analyze_topology(const TriangleMesh& mesh) {
  MeshTopology topo;
  std::map<Vec3, int, LexLess> weld;
  std::vector<int> id(mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    id[i] = weld.emplace(mesh.vertices[i], static_cast<int>(weld.size())).first->second;
  topo.distinct_vertices = weld.size();

  // For each undirected edge (a < b): how often it is used as a->b and as b->a.
  std::map<std::pair<int, int>, std::pair<int, int>> uses;
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const int a = id[t[k]], b = id[t[(k + 1) % 3]];
      if (a == b) continue;  // collapsed edge of a degenerate face
      if (a < b)
        ++uses[{a, b}].first;
      else
        ++uses[{b, a}].second;
    }
  }
  topo.edges = uses.size();
  for (const auto& [edge, count] : uses) {
    const int total = count.first + count.second;
    if (total == 1)
      ++topo.boundary_edges;
    else if (total > 2)
      ++topo.non_manifold_edges;
    else if (count.first != 1)
      ++topo.misoriented_edges;
  }
  return topo;
}

}  // namespace cdecom
