// The tessellated methods' fixed topology and their refit variants: one layout per arm (the same
// triangles for every configuration, vertices moved in place exactly as a new tessellation would
// place them), refit giving the same verdicts (and FCL distances) as rebuild on a sequence of
// configurations, FCL's bounding volumes agreeing, Bullet's quantization-box fallback, the option
// grammar of --method names.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "baseline_scenes.h"
#include "bullet_gimpact_method.h"
#include "cdecom/error.h"
#include "cdecom/io/random_configurations.h"
#include "cdecom/methods/arm_tessellation.h"

using namespace cdecom;
using namespace cdecom::test;

namespace {

ArmDescription octarm_description() {
  ArmDescription d;
  d.sections = {{0.045, 0.25, 0.40, 8.0}, {0.035, 0.20, 0.35, 10.0}, {0.025, 0.15, 0.30, 12.0}};
  return d;
}

// An object the arm reaches about half of the time: a sphere and a box beside the base.
TriangleMesh reachable_object() {
  TriangleMesh a = make_sphere_with_triangles(Vec3(0.12, 0.05, 0.5), 0.12, 3000);
  const TriangleMesh b = make_box(Vec3(-0.35, -0.3, 0.2), Vec3(-0.2, 0.3, 0.35));
  const int offset = static_cast<int>(a.vertices.size());
  a.vertices.insert(a.vertices.end(), b.vertices.begin(), b.vertices.end());
  for (auto t : b.triangles) a.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  return a;
}

std::string message_of(const std::string& spec) {
  try {
    make_method(spec, CapModel::flat);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(TessellationLayout, FixedPerArmFromTheLengthRanges) {
  const ArmDescription d = octarm_description();
  const TessellationLayout l = tessellation_layout(d, CapModel::flat, 2000);
  // Square cells on section 1 at its longest: m = round(√(2000 π 0.045 / 0.40)) = round(26.59) = 27,
  // rings round(2000 / 54) = 37.
  EXPECT_EQ(l.segments, 27);
  ASSERT_EQ(l.rings.size(), 3u);
  EXPECT_EQ(l.rings[0], 37);
  EXPECT_EQ(l.rings[1], 32);  // round(37 · 0.35/0.40) = round(32.4)
  EXPECT_EQ(l.rings[2], 28);  // round(37 · 0.30/0.40) = round(27.75)
  for (const CapModel caps : {CapModel::flat, CapModel::round}) {
    const TessellationLayout lc = tessellation_layout(d, caps, 500);
    const std::vector<Arm> arms = random_configurations(d, 50, 11);
    const TriangleMesh first = tessellate_arm(arms[0], lc);
    TriangleMesh moved = first;
    for (const Arm& a : arms) {
      const TriangleMesh fresh = tessellate_arm(a, lc);
      EXPECT_EQ(fresh.triangles, first.triangles) << to_string(caps);  // the topology never changes
      update_tessellation(a, lc, moved.vertices);
      ASSERT_EQ(moved.vertices.size(), fresh.vertices.size());
      for (std::size_t v = 0; v < fresh.vertices.size(); ++v) ASSERT_EQ(moved.vertices[v], fresh.vertices[v]) << v;
    }
  }
}

TEST(TessellationLayout, RejectsWhatItCannotMesh) {
  ArmDescription d = octarm_description();
  EXPECT_THROW(tessellation_layout(d, CapModel::flat, 23), InputError);
  d.sections[1].length_max.reset();
  EXPECT_THROW(tessellation_layout(d, CapModel::flat, 2000), InputError);
  // A configuration whose radii are not the layout's is no configuration of that arm.
  const TessellationLayout l = tessellation_layout(octarm_description(), CapModel::flat, 500);
  Arm other = random_configurations(octarm_description(), 1, 3)[0];
  other.sections[2].w = 0.03;
  EXPECT_THROW(tessellate_arm(other, l), InputError);
  TriangleMesh m = tessellate_arm(random_configurations(octarm_description(), 1, 4)[0], l);
  const std::vector<Vec3> before = m.vertices;
  EXPECT_THROW(update_tessellation(other, l, m.vertices), InputError);
  EXPECT_EQ(m.vertices, before);  // validated before anything is written
}

// Refit changes the time, never the answer: every variant against its rebuild, one object, a
// sequence of 150 configurations (the refit path reuses the last one's hierarchy).
class RefitVariant : public ::testing::TestWithParam<const char*> {};

TEST_P(RefitVariant, SameVerdictsAndDistancesAsRebuild) {
  const std::string refit_name = GetParam();
  const std::string rebuild_name = refit_name.substr(0, refit_name.rfind(':'));  // drop ":refit"
  const std::string base_name = rebuild_name.substr(0, rebuild_name.find(':', rebuild_name.find(':') + 1));
  const TriangleMesh object = reachable_object();
  const ArmDescription d = octarm_description();
  for (const CapModel caps : {CapModel::flat, CapModel::round}) {
    auto refit = make_method(refit_name, caps), rebuild = make_method(rebuild_name, caps), base = make_method(base_name, caps);
    EXPECT_EQ(refit->name(), refit_name);
    for (auto* m : {refit.get(), rebuild.get(), base.get()}) {
      m->prepare_arm(d);
      m->prepare(object);
    }
    int hits = 0;
    for (const Arm& a : random_configurations(d, 150, 5)) {
      for (auto* m : {refit.get(), rebuild.get(), base.get()}) m->set_configuration(a);
      const bool hit = rebuild->collide();
      hits += hit;
      ASSERT_EQ(refit->collide(), hit) << to_string(caps);
      ASSERT_EQ(base->collide(), hit) << to_string(caps) << " " << base_name;  // bounding volumes agree
      if (rebuild->distance()) {
        ASSERT_NEAR(*refit->distance(), *rebuild->distance(), 1e-9);
        ASSERT_NEAR(*base->distance(), *rebuild->distance(), 1e-6);  // up to FCL's BV-dependent tolerances
      }
    }
    EXPECT_GT(hits, 30) << to_string(caps);   // both outcomes occur often
    EXPECT_LT(hits, 120) << to_string(caps);
  }
}

INSTANTIATE_TEST_SUITE_P(Baselines, RefitVariant,
                         ::testing::Values("ode-opcode:500:refit", "bullet-gimpact:500:refit", "fcl-mesh:500:refit",
                                           "fcl-mesh:500:aabb:refit", "fcl-mesh:500:rss:refit",
                                           "fcl-mesh:500:kios:refit"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (c == '-' || c == ':') c = '_';
                           return n;
                         });

TEST(RefitVariant, AnInvalidConfigurationLeavesNoStaleAnswer) {
  const ArmDescription d = octarm_description();
  for (const char* spec : {"ode-opcode:500:refit", "bullet-gimpact:500:refit", "fcl-mesh:500:refit"}) {
    auto m = make_method(spec, CapModel::flat);
    m->prepare_arm(d);
    m->prepare(crossing_box(octarm()));
    m->set_configuration(octarm());
    ASSERT_TRUE(m->collide()) << spec;
    Arm bad = octarm();
    bad.sections[1].s = -1;
    EXPECT_THROW(m->set_configuration(bad), InputError) << spec;
    m->set_configuration(octarm());  // and it recovers: a new mesh, the right answer
    EXPECT_TRUE(m->collide()) << spec;
  }
}

TEST(BulletRefit, RebuildsWhenTheArmLeavesTheQuantizationBox) {
  // GImpact quantizes over the built mesh's box enlarged by 1 unit: moving the arm's base 3 m away
  // leaves it, so the refit variant must rebuild (and answer like the rebuild variant).
  BulletGImpactMethod refit(500, CapModel::flat, HierarchyUpdate::refit), rebuild(500, CapModel::flat);
  Arm near = octarm(), far = octarm();
  far.base.translation() = Vec3(3, 0, 0);
  const TriangleMesh object = crossing_box(far);
  for (auto* m : {&refit, &rebuild}) {
    m->prepare_arm(octarm_description());
    m->prepare(object);
    m->set_configuration(near);
  }
  EXPECT_EQ(refit.refit_fallbacks(), 0u);
  for (auto* m : {&refit, &rebuild}) m->set_configuration(far);
  EXPECT_EQ(refit.refit_fallbacks(), 1u);
  EXPECT_TRUE(rebuild.collide());
  EXPECT_TRUE(refit.collide());
  // A move inside the box is refit in place.
  Arm nearby = far;
  nearby.sections[0].kappa = 1.0;
  for (auto* m : {&refit, &rebuild}) m->set_configuration(nearby);
  EXPECT_EQ(refit.refit_fallbacks(), 1u);
  EXPECT_EQ(refit.collide(), rebuild.collide());
}

TEST(MethodNames, OptionsAndTheirErrors) {
  EXPECT_EQ(make_method("fcl-mesh:2000:obbrss:rebuild", CapModel::flat)->name(), "fcl-mesh:2000");
  EXPECT_EQ(make_method("fcl-mesh:2000:refit:aabb", CapModel::flat)->name(), "fcl-mesh:2000:aabb:refit");
  EXPECT_EQ(make_method("ode-opcode:2000:rebuild", CapModel::flat)->name(), "ode-opcode:2000");
  EXPECT_EQ(make_method("bullet-gimpact:2000:refit", CapModel::round)->name(), "bullet-gimpact:2000:refit");
  EXPECT_NE(message_of("fcl-mesh:2000:refit:rebuild").find("exclude each other"), std::string::npos);
  EXPECT_NE(message_of("fcl-mesh:2000:aabb:rss").find("exclude each other"), std::string::npos);
  EXPECT_NE(message_of("ode-opcode:2000:aabb").find("unknown option 'aabb'"), std::string::npos);
  EXPECT_NE(message_of("ode-opcode:2000:aabb").find("[:rebuild|refit]"), std::string::npos);
  EXPECT_NE(message_of("fcl-capsules:8:refit").find("takes no options"), std::string::npos);
  EXPECT_NE(message_of("cgal-points:2000:refit").find("takes no options"), std::string::npos);
  EXPECT_NE(message_of("fcl-mesh:2000::refit").find("empty option"), std::string::npos);
  EXPECT_NE(message_of("fcl-mesh:x:refit").find("positive integer"), std::string::npos);
}
