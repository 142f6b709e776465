#include "cdecom/io/scene.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cdecom/error.h"
#include "cdecom/mesh/procedural.h"

namespace cdecom {

namespace {

using nlohmann::json;

// Procedural objects up to ten million triangles: far beyond any scene of the benchmarks, and
// small enough that a typo cannot ask for more memory than the machine has.
constexpr double kMaxTriangles = 1e7;

struct Reader {
  std::string source;
  [[noreturn]] void fail(const std::string& what) const { throw InputError(source + ": " + what); }
  double number(const json& j, const std::string& key) const {
    if (!j.contains(key) || !j[key].is_number()) fail(key + ": must be a number");
    const double v = j[key].get<double>();
    if (!std::isfinite(v)) fail(key + ": must be finite");
    return v;
  }
  // A count: an integer in [lo, hi]. Checked before the cast, which is undefined beyond int's range
  // (UBSan would report it; seen while writing fuzz_scene_json).
  int integer(const json& j, const std::string& key, double lo, double hi) const {
    const double v = number(j, key);
    if (v != std::floor(v) || v < lo || v > hi)
      fail(key + ": must be an integer from " + std::to_string(static_cast<long long>(lo)) + " to " +
           std::to_string(static_cast<long long>(hi)));
    return static_cast<int>(v);
  }
  Vec3 triple(const json& j, const std::string& key, const Vec3& fallback) const {
    if (!j.contains(key)) return fallback;
    const json& a = j[key];
    if (!a.is_array() || a.size() != 3) fail(key + ": must be an array of three numbers");
    Vec3 v;
    for (int k = 0; k < 3; ++k) {
      if (!a[k].is_number()) fail(key + ": must be an array of three numbers");
      v[k] = a[k].get<double>();
    }
    if (!v.allFinite()) fail(key + ": must be finite");
    return v;
  }
};

TriangleMesh procedural_object(const json& p, const Reader& r, std::string& described) {
  if (!p.is_object() || !p.contains("shape") || !p["shape"].is_string())
    r.fail("procedural: must be an object with a \"shape\" (sphere, box, cylinder, clutter)");
  const std::string shape = p["shape"].get<std::string>();
  described = "procedural " + p.dump();
  try {
    if (shape == "sphere")
      return make_sphere_with_triangles(r.triple(p, "centre", Vec3::Zero()), r.number(p, "radius"),
                                        r.integer(p, "triangles", 12, kMaxTriangles));
    if (shape == "box") return make_box(r.triple(p, "min", Vec3::Zero()), r.triple(p, "max", Vec3::Zero()));
    if (shape == "cylinder")
      return make_cylinder(r.triple(p, "base", Vec3::Zero()), r.number(p, "radius"), r.number(p, "height"),
                           r.integer(p, "segments", 3, kMaxTriangles / 4));
    if (shape == "clutter")
      return make_box_clutter(r.triple(p, "min", Vec3::Zero()), r.triple(p, "max", Vec3::Zero()),
                              r.integer(p, "count", 1, kMaxTriangles / 12),
                              static_cast<std::uint64_t>(r.integer(p, "seed", 0, 2147483647)));
  } catch (const InputError& e) {
    r.fail(std::string("procedural ") + e.what());
  }
  r.fail("procedural.shape: unknown shape '" + shape + "' (sphere, box, cylinder, clutter)");
}

}  // namespace

Scene load_scene(const std::string& path) {
  const Reader r{path};
  std::ifstream in(path);
  if (!in) r.fail("cannot be opened for reading");
  std::stringstream ss;
  ss << in.rdbuf();
  json doc;
  try {
    doc = json::parse(ss.str());
  } catch (const json::exception& e) {
    r.fail(std::string("not valid JSON: ") + e.what());
  }
  if (!doc.is_object()) r.fail("top level must be an object");
  for (const auto& [key, value] : doc.items())
    if (key != "name" && key != "description" && key != "arm" && key != "mesh" && key != "scale" &&
        key != "rotate_rpy" && key != "translate" && key != "procedural")
      r.fail("unknown key \"" + key + "\"");
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  auto relative = [&](const std::string& key) {
    if (!doc.contains(key) || !doc[key].is_string()) r.fail(key + ": must be a file name");
    const std::filesystem::path p = doc[key].get<std::string>();
    return (p.is_absolute() ? p : dir / p).lexically_normal().string();
  };
  Scene scene;
  scene.path = path;
  if (doc.contains("name") && !doc["name"].is_string()) r.fail("name: must be a string");
  scene.name = doc.value("name", std::filesystem::path(path).stem().string());
  scene.arm = load_arm_description(relative("arm"));
  if (doc.contains("mesh") == doc.contains("procedural")) r.fail("give exactly one of \"mesh\" and \"procedural\"");
  if (doc.contains("mesh")) {
    MeshPose pose;
    if (doc.contains("scale")) pose.scale = r.number(doc, "scale");
    pose.rpy = r.triple(doc, "rotate_rpy", Vec3::Zero());
    pose.translation = r.triple(doc, "translate", Vec3::Zero());
    scene.object_source = relative("mesh");
    LoadedMesh m = load_mesh(scene.object_source, pose);
    scene.object = std::move(m.mesh);
    scene.closed = m.topology.closed();
  } else {
    scene.object = procedural_object(doc["procedural"], r, scene.object_source);
    scene.closed = analyze_topology(scene.object).closed();
  }
  return scene;
}

}  // namespace cdecom
