// Scene files and random configuration sets: reproducible, within the arm's ranges, valid, and
// placed so that about half of the random configurations collide (architecture.md, benchmark
// protocol), which is what makes accuracy measurable.
#include <cmath>
#include <filesystem>

#include "cdecom/io/random_configurations.h"
#include "cdecom/io/scene.h"
#include "cdecom/query/batch.h"
#include "test_helpers.h"

using namespace cdecom;
using cdecom::testing::expect_input_error;
using cdecom::testing::write_file;

namespace {
std::string scene_path(const std::string& name) { return std::string(CDECOM_DATASETS) + "/scenes/" + name + ".json"; }
}  // namespace

TEST(RandomConfigurations, ReproducibleWithinRangesAndValid) {
  const ArmDescription arm = load_arm_description(std::string(CDECOM_DATASETS) + "/arms/octarm.json");
  const auto a = random_configurations(arm, 500, 7), b = random_configurations(arm, 500, 7);
  const auto c = random_configurations(arm, 500, 8);
  ASSERT_EQ(a.size(), 500u);
  EXPECT_EQ(a[123].sections[2].kappa, b[123].sections[2].kappa);
  EXPECT_NE(a[123].sections[2].kappa, c[123].sections[2].kappa);
  double min_k = 1e9, max_k = -1e9;
  for (const Arm& x : a) {
    validate_arm(x, CapModel::flat);  // the ranges keep |κ|w < 1
    for (std::size_t i = 0; i < 3; ++i) {
      const SectionShape& s = arm.sections[i];
      EXPECT_GE(x.sections[i].s, *s.length_min);
      EXPECT_LE(x.sections[i].s, *s.length_max);
      EXPECT_LE(std::abs(x.sections[i].kappa), *s.curvature_max);
      EXPECT_LE(std::abs(x.sections[i].phi), std::acos(-1.0));
      EXPECT_EQ(x.sections[i].w, s.radius);
    }
    min_k = std::min(min_k, x.sections[0].kappa);
    max_k = std::max(max_k, x.sections[0].kappa);
  }
  EXPECT_LT(min_k, -7.5);  // the whole range is used
  EXPECT_GT(max_k, 7.5);
  expect_input_error([] { random_configurations(parse_arm_description("{\"sections\":[{\"radius\":0.1}]}", "a"), 1, 1); },
                     {"sections[0]", "need length_min"});
}

// Thin-motion searches draw candidates one at a time: the stream must be the same sequence.
TEST(RandomConfigurations, StreamIsTheSameSequence) {
  const ArmDescription arm = load_arm_description(std::string(CDECOM_DATASETS) + "/arms/octarm.json");
  const auto a = random_configurations(arm, 300, 7);
  RandomConfigurationStream stream(arm, 7);
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Arm b = stream.next();
    ASSERT_EQ(b.sections.size(), a[i].sections.size());
    for (std::size_t j = 0; j < b.sections.size(); ++j) {
      EXPECT_EQ(b.sections[j].kappa, a[i].sections[j].kappa) << i;
      EXPECT_EQ(b.sections[j].s, a[i].sections[j].s) << i;
      EXPECT_EQ(b.sections[j].phi, a[i].sections[j].phi) << i;
    }
  }
  expect_input_error([] { RandomConfigurationStream(parse_arm_description("{\"sections\":[{\"radius\":0.1}]}", "a"), 1); },
                     {"sections[0]", "need length_min"});
}

TEST(Scenes, AboutHalfOfRandomConfigurationsCollide) {
  for (const std::string name : {"teapot", "bunny", "sphere", "clutter"}) {
    const Scene scene = load_scene(scene_path(name));
    EXPECT_EQ(scene.name, name);
    EXPECT_EQ(scene.closed, name == "sphere" || name == "clutter") << name;
    const ExactObject object = prepare_object(scene.object);
    const auto hits = collide_batch(random_configurations(scene.arm, 1000, 11), CapModel::flat, object);
    double fraction = 0;
    for (auto h : hits) fraction += h;
    fraction /= hits.size();
    EXPECT_GT(fraction, 0.35) << name;
    EXPECT_LT(fraction, 0.65) << name;
  }
}

TEST(Scenes, TeapotSceneIsTheTeapotInMetres) {
  const Scene s = load_scene(scene_path("teapot"));
  EXPECT_EQ(s.object.triangles.size(), 992u);
  EXPECT_NEAR(bounding_box(s.object).sizes().x(), 0.35, 0.001);
}

TEST(Scenes, BadScenesNameTheFileAndElement) {
  const std::string arm = (std::filesystem::path(CDECOM_DATASETS) / "arms/octarm.json").string();
  auto bad = [&](const std::string& name, const std::string& json, std::initializer_list<std::string> parts) {
    expect_input_error([&] { load_scene(write_file(name, json)); }, parts);
  };
  bad("s1.json", "{\"arm\": \"" + arm + "\"}", {"s1.json", "exactly one of \"mesh\" and \"procedural\""});
  bad("s2.json", "{\"arm\": \"" + arm + "\", \"mesh\": \"nowhere.ply\"}", {"nowhere.ply", "no such file"});
  bad("s3.json", "{\"arm\": \"" + arm + "\", \"procedural\": {\"shape\": \"torus\"}}", {"s3.json", "unknown shape 'torus'"});
  bad("s4.json", "{\"arm\": \"" + arm + "\", \"procedural\": {\"shape\": \"sphere\", \"radius\": -1, \"triangles\": 100}}",
      {"s4.json", "procedural", "radius"});
  bad("s5.json", "{\"arm\": \"" + arm + "\", \"mesh\": \"x.ply\", \"scale\": \"big\"}", {"s5.json", "scale: must be a number"});
  bad("s6.json", "{\"arm\": \"" + arm + "\", \"mesh\": \"x.ply\", \"translate\": [1, 2]}", {"translate", "three numbers"});
  bad("s7.json", "{\"arm\": \"" + arm + "\", \"meshes\": 1}", {"unknown key \"meshes\""});
  // Seen while writing fuzz_scene_json: a count beyond int was cast (undefined behaviour), a non-string name threw
  // nlohmann's type_error instead of InputError.
  bad("s8.json", "{\"arm\": \"" + arm + "\", \"procedural\": {\"shape\": \"sphere\", \"radius\": 1, \"triangles\": 1e300}}",
      {"s8.json", "triangles: must be an integer from 12 to 10000000"});
  bad("s9.json", "{\"arm\": \"" + arm + "\", \"procedural\": {\"shape\": \"cylinder\", \"radius\": 1, \"height\": 1, \"segments\": 3.5}}",
      {"s9.json", "segments: must be an integer"});
  bad("s10.json", "{\"name\": 5, \"arm\": \"" + arm + "\", \"procedural\": {\"shape\": \"box\", \"max\": [1, 1, 1]}}",
      {"s10.json", "name: must be a string"});
  bad("s8.json", "{\"mesh\": \"x.ply\"}", {"s8.json", "arm: must be a file name"});
}

// The thin objects of the motion benchmark (issue 10): a closed plate 1 mm thick and a closed
// wire-like tube of radius 2 mm, both procedural.
TEST(Scenes, ThinObjectsForMotions) {
  const Scene plate = load_scene(scene_path("plate"));
  EXPECT_TRUE(plate.closed);
  const Eigen::AlignedBox3d pb = bounding_box(plate.object);
  EXPECT_NEAR(pb.max().x() - pb.min().x(), 1e-3, 1e-12);
  EXPECT_GT(pb.max().z() - pb.min().z(), 0.1);
  const Scene wire = load_scene(scene_path("wire"));
  EXPECT_TRUE(wire.closed);
  const Eigen::AlignedBox3d wb = bounding_box(wire.object);
  const Vec3 axis = wb.center();
  int rim = 0;
  for (const Vec3& v : wire.object.vertices) {
    const double r = std::hypot(v.x() - axis.x(), v.y() - axis.y());
    if (r < 1e-9) continue;  // the centres of the fan caps
    EXPECT_NEAR(r, 2e-3, 1e-12);
    ++rim;
  }
  EXPECT_GE(rim, 64);
  EXPECT_NEAR(wb.max().z() - wb.min().z(), 1.0, 1e-12);
}

// Multi-object scenes (issue 12 item 1): every object is loaded with its pose, the soup is their
// concatenation, and the merge rule of scene.h holds: on the soup the exact verdict equals "any
// object collides", checked object by object on random configurations (closed and open objects mixed).
TEST(Scenes, MultiObjectSoupEqualsAnyObject) {
  for (const std::string name : {"shelf", "wall-hole", "thin", "clutter-mesh"}) {
    const Scene scene = load_scene(scene_path(name));
    ASSERT_GE(scene.objects.size(), 2u) << name;
    std::size_t triangles = 0;
    std::vector<ExactObject> parts;
    for (const SceneObject& o : scene.objects) {
      triangles += o.mesh.triangles.size();
      parts.push_back(prepare_object(o.mesh));
      EXPECT_EQ(parts.back().closed, o.closed) << name << " " << o.name;
    }
    EXPECT_EQ(scene.object.triangles.size(), triangles) << name;
    const ExactObject soup = prepare_object(scene.object);
    int hits = 0;
    for (const Arm& q : random_configurations(scene.arm, 300, 12)) {
      bool any = false;
      for (const ExactObject& p : parts) any = any || collide(q, CapModel::flat, p);
      EXPECT_EQ(collide(q, CapModel::flat, soup), any) << name;
      hits += any;
    }
    EXPECT_GT(hits, 0) << name;  // the objects are within reach
    EXPECT_LT(hits, 300) << name;
  }
  // Named objects and their closedness: the shelf's boards are closed boxes, the teapot is open.
  const Scene shelf = load_scene(scene_path("shelf"));
  ASSERT_EQ(shelf.objects.size(), 7u);
  EXPECT_EQ(shelf.objects[0].name, "board-low");
  EXPECT_TRUE(shelf.objects[0].closed);
  EXPECT_EQ(shelf.objects[5].name, "teapot");
  EXPECT_FALSE(shelf.objects[5].closed);
  EXPECT_FALSE(shelf.closed);                                // one open object: the soup is open
  // Four closed boxes meeting at faces: each closed, the soup not (coincident vertices make its edges
  // non-manifold), which the merge rule makes harmless.
  for (const SceneObject& o : load_scene(scene_path("wall-hole")).objects) EXPECT_TRUE(o.closed) << o.name;
  // The thin scene's plate is 1 mm thick and its wires 1 mm in radius.
  const Scene thin = load_scene(scene_path("thin"));
  EXPECT_NEAR(bounding_box(thin.objects[0].mesh).sizes().x(), 1e-3, 1e-12);
  EXPECT_NEAR(bounding_box(thin.objects[2].mesh).sizes().x(), 2e-3, 1e-12);
  // The single-object form gives one object, as before.
  const Scene teapot = load_scene(scene_path("teapot"));
  ASSERT_EQ(teapot.objects.size(), 1u);
  EXPECT_EQ(teapot.objects[0].mesh.triangles.size(), teapot.object.triangles.size());
}

TEST(Scenes, BadMultiObjectScenesNameTheElement) {
  const std::string arm = (std::filesystem::path(CDECOM_DATASETS) / "arms/octarm.json").string();
  const std::string box = "{\"shape\": \"box\", \"min\": [0.5, 0, 0], \"max\": [0.6, 0.1, 0.1]}";
  auto bad = [&](const std::string& name, const std::string& objects, std::initializer_list<std::string> parts) {
    expect_input_error([&] { load_scene(write_file(name, "{\"arm\": \"" + arm + "\", " + objects + "}")); }, parts);
  };
  bad("m1.json", "\"objects\": []", {"m1.json", "objects: must be a non-empty array"});
  bad("m2.json", "\"objects\": [{\"procedural\": " + box + "}, {\"procedural\": " + box + ", \"colour\": 1}]",
      {"m2.json", "objects[1]", "unknown key \"colour\""});
  bad("m3.json", "\"objects\": [{\"procedural\": " + box + "}], \"mesh\": \"x.ply\"",
      {"m3.json", "mesh: not beside \"objects\""});
  bad("m4.json", "\"objects\": [{\"procedural\": " + box + "}, {\"name\": \"a\"}]",
      {"m4.json", "objects[1]", "exactly one of \"mesh\" and \"procedural\""});
  bad("m5.json", "\"objects\": [{\"procedural\": " + box + ", \"scale\": 2}]",
      {"m5.json", "objects[0]", "scale: only for a \"mesh\""});
  bad("m6.json", "\"objects\": [{\"procedural\": " + box + "}, {\"procedural\": {\"shape\": \"box\", \"min\": [-1, -1, -1], \"max\": [1, 1, 1]}}]",
      {"m6.json", "objects[1]", "arm base (the origin) is inside this closed object"});
  bad("m7.json", "\"objects\": [{\"procedural\": {\"shape\": \"sphere\", \"radius\": -1, \"triangles\": 100}}]",
      {"m7.json", "objects[0]", "radius"});
  bad("m8.json", "\"objects\": [{\"mesh\": \"nowhere.ply\", \"translate\": [1, 2]}]", {"m8.json", "objects[0]", "translate", "three numbers"});
  bad("m9.json", "\"objects\": [5]", {"m9.json", "objects[0]: must be an object"});
  bad("m10.json", "\"objects\": [{\"name\": 3, \"procedural\": " + box + "}]", {"m10.json", "objects[0]: name: must be a string"});
}
