#pragma once
// Closedness of a triangle mesh: a mesh bounds a solid (containment counts, design note §5) only if
// every edge is shared by exactly two faces that traverse it in opposite directions.
#include <cstddef>

#include "cdecom/mesh/triangle_mesh.h"

namespace cdecom {

struct MeshTopology {
  std::size_t distinct_vertices = 0;   // after welding vertices with identical coordinates
  std::size_t edges = 0;               // distinct undirected edges
  std::size_t boundary_edges = 0;      // used by one face
  std::size_t non_manifold_edges = 0;  // used by three or more faces
  std::size_t misoriented_edges = 0;   // used by two faces in the same direction
  bool closed() const { return edges > 0 && boundary_edges + non_manifold_edges + misoriented_edges == 0; }
};

// Vertices are welded by exact position, because loaders (STL, Collada) duplicate them per face.
MeshTopology analyze_topology(const TriangleMesh& mesh);

}  // namespace cdecom
