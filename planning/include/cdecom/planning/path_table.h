#pragma once
// A path as a configuration table (the `check` format: header kappa1,s1,phi1,..., one state per
// row, %.17g so it reads back to the bit), and the world-space scene soup as OBJ (also %.17g, read
// back to the bit by io's own OBJ reader) so `cdecom check-motion --mesh` can verify a path.
#include <string>
#include <vector>

#include "cdecom/arm.h"
#include "cdecom/mesh/triangle_mesh.h"

namespace cdecom::planning {

std::string path_table(const std::vector<Arm>& path);
// The table's edges as check-motion's FROM and TO tables (rows 1..n-1 and 2..n).
std::string path_edges_from(const std::vector<Arm>& path);
std::string path_edges_to(const std::vector<Arm>& path);
std::string obj_text(const TriangleMesh& mesh);

}  // namespace cdecom::planning
