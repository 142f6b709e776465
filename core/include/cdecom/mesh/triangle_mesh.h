#pragma once
// The object representation every method shares: an indexed triangle mesh.
#include <array>
#include <vector>

#include "cdecom/types.h"

namespace cdecom {

struct TriangleMesh {
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise seen from outside when closed

  std::size_t bytes() const {
    return vertices.size() * sizeof(Vec3) + triangles.size() * sizeof(std::array<int, 3>);
  }
};

// Axis-aligned bounds of the vertices; an empty box (min > max) for an empty mesh.
Eigen::AlignedBox3d bounding_box(const TriangleMesh& mesh);

// Applies p -> pose * p to every vertex (an isometry keeps orientation and closedness).
void transform(TriangleMesh& mesh, const Frame& pose);

}  // namespace cdecom
