#include "harness.h"

#include <cstdio>
#include <sstream>

#include "cdecom/error.h"
#include "cdecom/io/configuration_table.h"
#include "cdecom/io/mesh_loader.h"
#include "cdecom/kinematics/forward.h"

namespace cdecom::harness {

Profile profile_by_name(const std::string& name) {
  Profile p;
  p.name = name;
  // Each tessellated family in the paper's protocol (rebuild) and in its fastest correct mode
  // (refit for ODE and Bullet; FCL's AABB rebuild, measured fastest in the headline comparison).
  p.paper_methods = {"exact",
                     "exact-nobvh",
                     "paper",
                     "ode-opcode:2000",
                     "ode-opcode:2000:refit",
                     "ode-opcode:8000",
                     "ode-opcode:8000:refit",
                     "fcl-mesh:2000",
                     "fcl-mesh:2000:aabb",
                     "fcl-mesh:8000",
                     "fcl-mesh:8000:aabb",
                     "bullet-gimpact:2000",
                     "bullet-gimpact:2000:refit",
                     "bullet-gimpact:8000",
                     "bullet-gimpact:8000:refit",
                     "fcl-capsules:16",
                     "cgal-points:2000",
                     "cgal-points:8000"};
  if (name == "smoke") {
    p.paper_repetitions = 2;
    p.random100 = 6;
    p.warm_repeats = 2;
    p.sweep_random = 6;
    p.sweep_near = 4;
    p.triangles = {250, 500};
    p.capsules = {2, 4};
    p.voxels_mm = {20};
    p.headline_triangles = {500};
    p.sweep_scenes = {"teapot"};
    p.paper_methods = {"exact", "paper", "ode-opcode:2000", "ode-opcode:2000:refit", "fcl-mesh:2000", "fcl-mesh:8000",
                       "fcl-capsules:4"};
    p.sphere_triangles = {100, 1000};
    p.bunny69k = false;
    p.object_configs = 6;
  } else if (name == "default") {
    p.paper_repetitions = 30;
    p.random100 = 100;
    p.warm_repeats = 5;
    p.sweep_random = 150;
    p.sweep_near = 50;
    p.triangles = {250, 500, 1000, 2000, 4000, 8000};
    p.capsules = {2, 4, 8, 16, 32, 64};
    p.voxels_mm = {40, 20, 10, 5};
    p.headline_triangles = {2000, 8000};
    p.sweep_scenes = {"teapot"};
    p.sphere_triangles = {100, 316, 1000, 3162, 10000, 31623, 100000};
    p.decimations = {1000, 4000, 16000};
    p.object_configs = 200;
  } else if (name == "full") {
    p.paper_repetitions = 100;
    p.random100 = 100;
    p.warm_repeats = 10;
    p.sweep_random = 300;
    p.sweep_near = 200;
    p.triangles = {250, 500, 1000, 2000, 4000, 8000, 16000, 32000};
    p.capsules = {2, 4, 8, 16, 32, 64};
    p.voxels_mm = {40, 20, 10, 5, 2};
    p.headline_triangles = {2000, 8000};
    p.sweep_scenes = {"teapot", "bunny"};
    p.sphere_triangles = {100, 316, 1000, 3162, 10000, 31623, 100000};
    p.decimations = {250, 1000, 2000, 4000, 8000, 16000, 32000};
    p.object_configs = 500;
  } else {
    throw InputError("--profile: unknown profile '" + name + "' (smoke, default, full)");
  }
  return p;
}

std::string datasets_dir() { return CDECOM_DATASETS; }

const Scene& scene(const std::string& name) {
  static std::map<std::string, Scene> cache;
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(name, load_scene(datasets_dir() + "/scenes/" + name + ".json")).first;
  return it->second;
}

// The 69k bunny posed onto the 3,851-triangle one: turned like the bunny scene (both files are y-up:
// their extents have the same ratios), then scaled and moved onto its bounding box (largest extent
// and centre).
TriangleMesh bunny69k_like_scene() {
  const std::string path = datasets_dir() + "/cache/bunny-69k.obj";
  const Eigen::AlignedBox3d target = bounding_box(scene("bunny").object);
  MeshPose pose;
  pose.rpy = Vec3(1.5707963267948966, 0, 0);
  const Eigen::AlignedBox3d b = bounding_box(load_mesh(path, pose).mesh);
  pose.scale = target.sizes().maxCoeff() / b.sizes().maxCoeff();
  pose.translation = target.center() - pose.scale * b.center();
  return load_mesh(path, pose).mesh;
}

std::vector<Arm> load_configs(const std::string& file, const Scene& scene) {
  std::vector<Arm> arms;
  for (const ConfigurationRow& row :
       load_configuration_table(datasets_dir() + "/configs/" + file, scene.arm, CapModel::flat)) {
    Arm a;
    a.sections = row.sections;
    arms.push_back(a);
  }
  return arms;
}

Arm section_arm(const Arm& arm, std::size_t i) {
  const ArmFrames frames = forward_kinematics(arm);
  Arm one;
  one.base = frames.start[i];
  one.sections = {arm.sections[i]};
  one.sections[0].phi = 0;
  // F_1 of the one-section arm must be the full arm's F_i: compare the tips.
  const ArmFrames check = forward_kinematics(one);
  if ((check.tip[0].translation() - frames.tip[i].translation()).norm() > 1e-9 ||
      (check.tip[0].linear() - frames.tip[i].linear()).norm() > 1e-9)
    throw std::logic_error("section_arm: base-frame convention mismatch");
  return one;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double x = p * static_cast<double>(v.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(x));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (x - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

double mean(const std::vector<double>& v) {
  if (v.empty()) return std::nan("");
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

std::string configs_csv(const std::vector<Arm>& arms) {
  std::ostringstream out;
  out << configuration_header(arms.empty() ? 3 : arms[0].sections.size()) << "\n";
  char buf[128];
  for (const Arm& a : arms) {
    for (std::size_t i = 0; i < a.sections.size(); ++i) {
      const Section& s = a.sections[i];
      std::snprintf(buf, sizeof buf, "%s%.17g,%.17g,%.17g", i ? "," : "", s.kappa, s.s, s.phi);
      out << buf;
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace cdecom::harness
