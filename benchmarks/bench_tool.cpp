// bench_tool: helpers of the benchmark harness.
//   bench_tool find-paper-configs [--seed S] [--out-dir DIR]
//       Seeded search, with the exact method, for the paper's Fig. 8 configurations: for the teapot
//       (Table II) and the bunny (Table III) one free, one colliding with section 3 only and one
//       colliding with section 2 only (per-section verdicts from each section alone, checked
//       against distance()'s reported section). Writes paper_table2_teapot.csv,
//       paper_table3_bunny.csv and table4_random100_teapot.csv (100 random, seed 2012) with the
//       `cdecom check` header.
//   bench_tool export-geometry --scene NAME --configs FILE.csv --row K --out-prefix P [--triangles N]
//       Writes P-arm.obj (the arm tessellated per section, one OBJ group per section),
//       P-object.obj (the posed object) and P-contacts.csv (object triangles meeting each
//       section, by the exact method), for the renders of results/plots/render_config*.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cdecom/error.h"
#include "cdecom/io/atomic_file.h"
#include "cdecom/io/configuration_table.h"
#include "cdecom/io/random_configurations.h"
#include "cdecom/kinematics/forward.h"
#include "cdecom/methods/arm_tessellation.h"
#include "cdecom/query/arm_mesh.h"
#include "harness.h"

using namespace cdecom;
using namespace cdecom::harness;

namespace {

std::string arg(int argc, char** argv, const std::string& flag, const std::string& fallback, bool required = false) {
  for (int i = 2; i + 1 < argc; ++i)
    if (flag == argv[i]) return argv[i + 1];
  if (required) throw InputError(flag + ": required");
  return fallback;
}

// Per-section verdict and separation of the arm's sections, each alone.
struct SectionReport {
  std::vector<bool> hit;
  std::vector<double> distance;
};

SectionReport per_section(const Arm& arm, const ExactObject& object) {
  SectionReport r;
  for (std::size_t i = 0; i < arm.sections.size(); ++i) {
    const ArmMeshDistance d = distance(section_arm(arm, i), CapModel::flat, object);
    r.hit.push_back(d.collision);
    r.distance.push_back(d.distance);
  }
  return r;
}

// Ray-parity inside test (majority over three ray directions), for open meshes such as the bunny
// with holes in its base: an arm threaded through the inside of an open object touches no face and
// is "free", but would not look like the paper's Fig. 8. Möller–Trumbore, counting crossings.
bool inside_by_parity(const TriangleMesh& m, const Vec3& p) {
  const Vec3 dirs[3] = {Vec3(1, 0.1234, 0.0567).normalized(), Vec3(-0.0711, 1, 0.2113).normalized(),
                        Vec3(0.1579, -0.0931, 1).normalized()};
  int votes = 0;
  for (const Vec3& d : dirs) {
    int crossings = 0;
    for (const auto& t : m.triangles) {
      const Vec3& a = m.vertices[static_cast<std::size_t>(t[0])];
      const Vec3 e1 = m.vertices[static_cast<std::size_t>(t[1])] - a, e2 = m.vertices[static_cast<std::size_t>(t[2])] - a;
      const Vec3 h = d.cross(e2);
      const double det = e1.dot(h);
      if (std::abs(det) < 1e-15) continue;
      const Vec3 q = p - a;
      const double u = q.dot(h) / det;
      if (u < 0 || u > 1) continue;
      const Vec3 r = q.cross(e1);
      const double v = d.dot(r) / det;
      if (v < 0 || u + v > 1) continue;
      if (e2.dot(r) / det > 0) ++crossings;
    }
    votes += crossings % 2;
  }
  return votes >= 2;
}

bool backbone_inside(const Arm& arm, const TriangleMesh& m) {
  const ArmFrames frames = forward_kinematics(arm);
  for (std::size_t i = 0; i < arm.sections.size(); ++i)
    for (int k = 0; k <= 10; ++k)
      if (inside_by_parity(m, backbone_point(frames.start[i], arm.sections[i].kappa, arm.sections[i].s * k / 10.0)))
        return true;
  return false;
}

// Want: 0 free (clearance in [margin, 0.1 m], the paper's hardest case for CD-ECoM: close but free),
// 1 section 3 only, 2 section 2 only; other sections at least `margin` away.
std::vector<Arm> find_three(const std::string& scene_name, std::uint64_t seed) {
  const Scene& sc = scene(scene_name);
  const ExactObject object = prepare_object(sc.object);
  const double margin = 0.01;
  std::vector<Arm> found(3);
  std::vector<bool> have(3, false);
  const std::vector<Arm> candidates = random_configurations(sc.arm, 200000, seed);
  std::size_t tried = 0;
  for (const Arm& a : candidates) {
    ++tried;
    const ArmMeshDistance whole = distance(a, CapModel::flat, object);
    const SectionReport r = per_section(a, object);
    int want = -1;
    if (!whole.collision && whole.distance >= margin && whole.distance <= 0.1) want = 0;
    if (whole.collision && r.hit[2] && !r.hit[0] && !r.hit[1] && r.distance[0] >= margin && r.distance[1] >= margin &&
        whole.section == 2)
      want = 1;
    if (whole.collision && r.hit[1] && !r.hit[0] && !r.hit[2] && r.distance[0] >= margin && r.distance[2] >= margin &&
        whole.section == 1)
      want = 2;
    if (want >= 0 && !have[static_cast<std::size_t>(want)] && !backbone_inside(a, sc.object)) {
      found[static_cast<std::size_t>(want)] = a;
      have[static_cast<std::size_t>(want)] = true;
      std::fprintf(stderr, "find-paper-configs: %s: config kind %d at candidate %zu\n", scene_name.c_str(), want, tried);
    }
    if (have[0] && have[1] && have[2]) return found;
  }
  throw std::runtime_error("find-paper-configs: " + scene_name + ": not all three found");
}

int find_paper_configs(int argc, char** argv) {
  const std::uint64_t seed = std::stoull(arg(argc, argv, "--seed", "2012"));
  const std::string dir = arg(argc, argv, "--out-dir", datasets_dir() + "/configs");
  write_file_atomically(dir + "/paper_table2_teapot.csv", configs_csv(find_three("teapot", seed)));
  write_file_atomically(dir + "/paper_table3_bunny.csv", configs_csv(find_three("bunny", seed + 1)));
  write_file_atomically(dir + "/table4_random100_teapot.csv",
                        configs_csv(random_configurations(scene("teapot").arm, 100, 2012)));
  std::fprintf(stderr, "find-paper-configs: wrote %s/{paper_table2_teapot,paper_table3_bunny,table4_random100_teapot}.csv\n",
               dir.c_str());
  return 0;
}

void write_obj(std::ostringstream& out, const TriangleMesh& m, std::size_t vertex_offset) {
  char buf[128];
  for (const Vec3& v : m.vertices) {
    std::snprintf(buf, sizeof buf, "v %.9g %.9g %.9g\n", v.x(), v.y(), v.z());
    out << buf;
  }
  for (const auto& t : m.triangles)
    out << "f " << t[0] + 1 + vertex_offset << " " << t[1] + 1 + vertex_offset << " " << t[2] + 1 + vertex_offset
        << "\n";
}

int export_geometry(int argc, char** argv) {
  const Scene& sc = scene(arg(argc, argv, "--scene", "", true));
  const std::string configs = arg(argc, argv, "--configs", "", true);
  const std::size_t row = std::stoul(arg(argc, argv, "--row", "", true));
  const std::string prefix = arg(argc, argv, "--out-prefix", "", true);
  const int n = std::stoi(arg(argc, argv, "--triangles", "2000"));
  const std::vector<ConfigurationRow> rows = load_configuration_table(configs, sc.arm, CapModel::flat);
  if (row < 1 || row > rows.size()) throw InputError("--row: 1.." + std::to_string(rows.size()));
  Arm arm;
  arm.sections = rows[row - 1].sections;

  std::ostringstream obj;
  obj << "# arm, one group per section (tessellated, " << n << " triangles per section)\n";
  std::size_t offset = 0;
  for (std::size_t i = 0; i < arm.sections.size(); ++i) {
    const TriangleMesh m = tessellate_arm(section_arm(arm, i), CapModel::flat, n);
    obj << "g section" << i + 1 << "\n";
    write_obj(obj, m, offset);
    offset += m.vertices.size();
  }
  write_file_atomically(prefix + "-arm.obj", obj.str());
  std::ostringstream o;
  o << "# object " << sc.name << "\n";
  write_obj(o, sc.object, 0);
  write_file_atomically(prefix + "-object.obj", o.str());

  // Object triangles meeting each section: each triangle alone as an (open) object.
  std::vector<PreparedArm> sections;
  for (std::size_t i = 0; i < arm.sections.size(); ++i) sections.push_back(prepare_arm(section_arm(arm, i), CapModel::flat));
  const ExactObject whole = prepare_object(sc.object);
  const ArmMeshDistance d = distance(arm, CapModel::flat, whole);
  std::ostringstream c;
  c << "triangle,section\n";
  for (std::size_t t = 0; t < sc.object.triangles.size(); ++t) {
    TriangleMesh one;
    for (int v : sc.object.triangles[t]) one.vertices.push_back(sc.object.vertices[static_cast<std::size_t>(v)]);
    one.triangles = {{0, 1, 2}};
    const ExactObject tri = prepare_object(one);
    for (std::size_t i = 0; i < sections.size(); ++i)
      if (collide(sections[i], tri)) c << t << "," << i + 1 << "\n";
  }
  write_file_atomically(prefix + "-contacts.csv", c.str());
  char buf[256];
  std::snprintf(buf, sizeof buf, "collision,distance,section\n%d,%.9g,%d\n", d.collision ? 1 : 0, d.distance,
                d.section + 1);
  write_file_atomically(prefix + "-summary.csv", buf);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string cmd = argc > 1 ? argv[1] : "";
    if (cmd == "find-paper-configs") return find_paper_configs(argc, argv);
    if (cmd == "export-geometry") return export_geometry(argc, argv);
    throw InputError("usage: bench_tool find-paper-configs|export-geometry ... (see the source's header)");
  } catch (const InputError& e) {
    std::fprintf(stderr, "bench_tool: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_tool: error: %s\n", e.what());
    return 1;
  }
}
