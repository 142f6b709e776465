#include "cdecom/planning/path_table.h"

#include <cstdio>

#include "cdecom/io/configuration_table.h"

namespace cdecom::planning {

namespace {
std::string rows(const std::vector<Arm>& path, std::size_t first, std::size_t last) {
  std::string out = path.empty() ? std::string() : configuration_header(path[0].sections.size()) + "\n";
  char buf[96];
  for (std::size_t k = first; k < last; ++k) {
    const Arm& q = path[k];
    for (std::size_t i = 0; i < q.sections.size(); ++i) {
      std::snprintf(buf, sizeof buf, "%s%.17g,%.17g,%.17g", i ? "," : "", q.sections[i].kappa, q.sections[i].s,
                    q.sections[i].phi);
      out += buf;
    }
    out += '\n';
  }
  return out;
}
}  // namespace

std::string path_table(const std::vector<Arm>& path) { return rows(path, 0, path.size()); }
std::string path_edges_from(const std::vector<Arm>& path) { return rows(path, 0, path.empty() ? 0 : path.size() - 1); }
std::string path_edges_to(const std::vector<Arm>& path) { return rows(path, path.empty() ? 0 : 1, path.size()); }

std::string obj_text(const TriangleMesh& mesh) {
  std::string out = "# cdecom scene soup, world coordinates (metres)\n";
  char buf[128];
  for (const Vec3& v : mesh.vertices) {
    std::snprintf(buf, sizeof buf, "v %.17g %.17g %.17g\n", v.x(), v.y(), v.z());
    out += buf;
  }
  for (const auto& t : mesh.triangles) {
    std::snprintf(buf, sizeof buf, "f %d %d %d\n", t[0] + 1, t[1] + 1, t[2] + 1);
    out += buf;
  }
  return out;
}

}  // namespace cdecom::planning
