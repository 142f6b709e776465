#include "decimate.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

#include <map>
#include <stdexcept>
#include <vector>

namespace cdecom::harness {

TriangleMesh decimate(const TriangleMesh& mesh, int target_triangles) {
  using K = CGAL::Simple_cartesian<double>;
  using SM = CGAL::Surface_mesh<K::Point_3>;
  namespace SMS = CGAL::Surface_mesh_simplification;
  SM sm;
  std::vector<SM::Vertex_index> v;
  v.reserve(mesh.vertices.size());
  for (const Vec3& p : mesh.vertices) v.push_back(sm.add_vertex(K::Point_3(p.x(), p.y(), p.z())));
  for (const auto& t : mesh.triangles)
    if (sm.add_face(v[static_cast<std::size_t>(t[0])], v[static_cast<std::size_t>(t[1])],
                    v[static_cast<std::size_t>(t[2])]) == SM::null_face())
      throw std::runtime_error("decimate: mesh is not a valid oriented 2-manifold");
  // A closed triangle mesh has 3F/2 edges.
  const SMS::Count_stop_predicate<SM> stop(static_cast<std::size_t>(target_triangles) * 3 / 2);
  SMS::edge_collapse(sm, stop);
  sm.collect_garbage();
  TriangleMesh out;
  std::map<SM::Vertex_index, int> index;
  for (SM::Vertex_index vi : sm.vertices()) {
    const K::Point_3& p = sm.point(vi);
    index[vi] = static_cast<int>(out.vertices.size());
    out.vertices.emplace_back(p.x(), p.y(), p.z());
  }
  for (SM::Face_index f : sm.faces()) {
    std::array<int, 3> tri{};
    int k = 0;
    for (SM::Vertex_index vi : CGAL::vertices_around_face(sm.halfedge(f), sm)) {
      if (k < 3) tri[static_cast<std::size_t>(k)] = index[vi];
      ++k;
    }
    if (k != 3) throw std::runtime_error("decimate: non-triangular face");
    out.triangles.push_back(tri);
  }
  return out;
}

}  // namespace cdecom::harness
