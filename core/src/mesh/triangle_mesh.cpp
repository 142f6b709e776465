#include "cdecom/mesh/triangle_mesh.h"

namespace cdecom {

Eigen::AlignedBox3d bounding_box(const TriangleMesh& mesh) {
  Eigen::AlignedBox3d box;  // default-constructed box is empty
  for (const Vec3& v : mesh.vertices) box.extend(v);
  return box;
}

void transform(TriangleMesh& mesh, const Frame& pose) {
  for (Vec3& v : mesh.vertices) v = pose * v;
}

}  // namespace cdecom
