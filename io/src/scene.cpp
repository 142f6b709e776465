#include "cdecom/io/scene.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cdecom/error.h"
#include "cdecom/mesh/procedural.h"
#include "cdecom/mesh/topology.h"
#include "cdecom/query/point_in_mesh.h"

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

// One object: "mesh" with its pose keys, or "procedural". `where` prefixes messages ("" at top
// level, "objects[2]: " inside the list).
SceneObject load_object(const json& o, const Reader& r, const std::filesystem::path& dir, const std::string& where) {
  auto fail = [&](const std::string& what) { r.fail(where + what); };
  if (o.contains("mesh") == o.contains("procedural")) fail("give exactly one of \"mesh\" and \"procedural\"");
  SceneObject obj;
  if (o.contains("mesh")) {
    if (!o["mesh"].is_string()) fail("mesh: must be a file name");
    const std::filesystem::path p = o["mesh"].get<std::string>();
    obj.source = (p.is_absolute() ? p : dir / p).lexically_normal().string();
    const Reader inner{r.source + (where.empty() ? "" : ": " + where.substr(0, where.size() - 2))};
    MeshPose pose;
    if (o.contains("scale")) pose.scale = inner.number(o, "scale");
    pose.rpy = inner.triple(o, "rotate_rpy", Vec3::Zero());
    pose.translation = inner.triple(o, "translate", Vec3::Zero());
    LoadedMesh m = load_mesh(obj.source, pose);
    obj.mesh = std::move(m.mesh);
    obj.closed = m.topology.closed();
  } else {
    for (const char* key : {"scale", "rotate_rpy", "translate"})
      if (o.contains(key)) fail(std::string(key) + ": only for a \"mesh\" (procedural objects give their geometry in place)");
    const Reader inner{r.source + (where.empty() ? "" : ": " + where.substr(0, where.size() - 2))};
    obj.mesh = procedural_object(o["procedural"], inner, obj.source);
    obj.closed = analyze_topology(obj.mesh).closed();
  }
  if (obj.mesh.triangles.empty()) fail("the object has no triangles");
  return obj;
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
        key != "rotate_rpy" && key != "translate" && key != "procedural" && key != "objects")
      r.fail("unknown key \"" + key + "\"");
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  Scene scene;
  scene.path = path;
  if (doc.contains("name") && !doc["name"].is_string()) r.fail("name: must be a string");
  if (doc.contains("description") && !doc["description"].is_string()) r.fail("description: must be a string");
  scene.name = doc.value("name", std::filesystem::path(path).stem().string());
  if (!doc.contains("arm") || !doc["arm"].is_string()) r.fail("arm: must be a file name");
  {
    const std::filesystem::path p = doc["arm"].get<std::string>();
    scene.arm = load_arm_description((p.is_absolute() ? p : dir / p).lexically_normal().string());
  }
  if (doc.contains("objects")) {
    for (const char* key : {"mesh", "procedural", "scale", "rotate_rpy", "translate"})
      if (doc.contains(key)) r.fail(std::string(key) + ": not beside \"objects\" (give it inside an object)");
    const json& list = doc["objects"];
    if (!list.is_array() || list.empty()) r.fail("objects: must be a non-empty array of objects");
    for (std::size_t k = 0; k < list.size(); ++k) {
      const std::string where = "objects[" + std::to_string(k) + "]: ";
      const json& o = list[k];
      if (!o.is_object()) r.fail(where + "must be an object");
      for (const auto& [key, value] : o.items())
        if (key != "name" && key != "mesh" && key != "scale" && key != "rotate_rpy" && key != "translate" &&
            key != "procedural")
          r.fail(where + "unknown key \"" + key + "\"");
      if (o.contains("name") && !o["name"].is_string()) r.fail(where + "name: must be a string");
      SceneObject obj = load_object(o, r, dir, where);
      obj.name = o.value("name", "objects[" + std::to_string(k) + "]");
      scene.objects.push_back(std::move(obj));
    }
  } else {
    SceneObject obj = load_object(doc, r, dir, "");
    obj.name = scene.name;
    scene.objects.push_back(std::move(obj));
  }
  // The merge rule of scene.h: the arm base (origin) must lie outside every closed object.
  for (std::size_t k = 0; k < scene.objects.size(); ++k) {
    const SceneObject& o = scene.objects[k];
    if (o.closed && point_in_closed_mesh(Vec3::Zero(), o.mesh))
      r.fail((doc.contains("objects") ? "objects[" + std::to_string(k) + "]: " : std::string()) +
             "the arm base (the origin) is inside this closed object, so every configuration collides");
  }
  std::string described;
  for (const SceneObject& o : scene.objects) {
    append(scene.object, o.mesh);
    described += (described.empty() ? "" : "; ") + o.source;
  }
  scene.object_source = scene.objects.size() == 1 ? scene.objects[0].source : described;
  scene.closed = analyze_topology(scene.object).closed();
  return scene;
}

}  // namespace cdecom
