// A small validation run in-process: the exact method against the oracle on random and
// near-contact configurations of the teapot (open) and sphere (closed) scenes, both cap models.
// Zero disagreements, and exact distances inside the certified bracket to 1e-9. Also the
// near-contact sets themselves: sides, certified band, reproducibility across thread counts.
#include <gtest/gtest.h>

#include <filesystem>

#include "cdecom/error.h"
#include "cdecom/groundtruth/configuration_sets.h"
#include "cdecom/groundtruth/oracle.h"
#include "cdecom/io/random_configurations.h"
#include "cdecom/io/scene.h"
#include "cdecom/methods/method.h"

namespace cdecom {
namespace {

bool scene_available(const std::string& name) {
  return name != "teapot" || std::filesystem::exists(std::string(CDECOM_DATASET_CACHE) + "/teapot.dae");
}

Scene scene_named(const std::string& name) { return load_scene(std::string(CDECOM_SCENE_DIR) + "/" + name + ".json"); }

double smallest_radius(const ArmDescription& a) {
  double w = 1e300;
  for (const SectionShape& s : a.sections) w = std::min(w, s.radius);
  return w;
}

void validate_exact(const Scene& scene, const Oracle& oracle, const std::vector<Arm>& arms, CapModel caps,
                    const std::string& what) {
  std::vector<OracleResult> truth(arms.size());
  parallel_for(arms.size(), 2, [&](std::size_t k) { truth[k] = oracle.evaluate(arms[k], caps); });
  const std::unique_ptr<Method> exact = make_method("exact", caps);
  exact->prepare(scene.object);
  int collide = 0, free = 0;
  for (std::size_t k = 0; k < arms.size(); ++k) {
    const OracleResult& t = truth[k];
    exact->set_configuration(arms[k]);
    const bool hit = exact->collide();
    const double d = *exact->distance();
    ASSERT_NE(t.verdict, Verdict::unresolved) << what << " config " << k;
    EXPECT_EQ(hit, t.verdict == Verdict::collide) << what << " config " << k << " [" << t.lo << ", " << t.hi << "]";
    EXPECT_GE(d, t.lo - 1e-9) << what << " config " << k;
    EXPECT_LE(d, t.hi + 1e-9) << what << " config " << k;
    (t.verdict == Verdict::collide ? collide : free)++;
  }
  EXPECT_GT(collide, 0) << what;
  EXPECT_GT(free, 0) << what;
}

class ValidationRun : public ::testing::TestWithParam<std::tuple<std::string, CapModel>> {};

TEST_P(ValidationRun, ExactAgreesWithTheOracle) {
  const auto [name, caps] = GetParam();
  if (!scene_available(name)) GTEST_SKIP() << name << " dataset not fetched";
  const Scene scene = scene_named(name);
  const Oracle oracle(scene.object, scene.closed);
  const std::string what = name + "/" + to_string(caps);
  validate_exact(scene, oracle, random_configurations(scene.arm, 200, 5), caps, what + " random");

  NearContactStats stats;
  const double band_rel = 1e-3, band = band_rel * smallest_radius(scene.arm);
  const std::vector<Arm> near = near_contact_configurations(oracle, scene.arm, caps, 100, band_rel, 6, 2, &stats);
  ASSERT_EQ(near.size(), 100u);
  EXPECT_GE(stats.candidates, 100u);
  // First half just free, second half just colliding, each certified inside its window.
  OracleOptions o;
  o.stop_at_collision = false;
  for (std::size_t k = 0; k < near.size(); ++k) {
    const OracleResult r = oracle.evaluate(near[k], caps, o);
    if (k < 50) {
      EXPECT_EQ(r.verdict, Verdict::free) << k;
      EXPECT_GT(r.clearance_lo, 0) << k;
      EXPECT_LE(r.clearance_hi, band * (1 + 1e-6)) << k;
    } else {
      EXPECT_EQ(r.verdict, Verdict::collide) << k;
      EXPECT_GE(r.clearance_lo, -band * (1 + 1e-6)) << k;
      EXPECT_LT(r.clearance_hi, 0) << k;
    }
  }
  validate_exact(scene, oracle, near, caps, what + " near");
}

INSTANTIATE_TEST_SUITE_P(Scenes, ValidationRun,
                         ::testing::Combine(::testing::Values("teapot", "sphere"),
                                            ::testing::Values(CapModel::flat, CapModel::round)),
                         [](const auto& info) {
                           return std::get<0>(info.param) + "_" + to_string(std::get<1>(info.param));
                         });

TEST(NearContactSet, OneNanoBandAndThreadIndependence) {
  const Scene scene = scene_named("sphere");
  const Oracle oracle(scene.object, scene.closed);
  const double band = 1e-9 * smallest_radius(scene.arm);
  for (CapModel caps : {CapModel::flat, CapModel::round}) {
    const std::vector<Arm> a = near_contact_configurations(oracle, scene.arm, caps, 6, 1e-9, 3, 1);
    const std::vector<Arm> b = near_contact_configurations(oracle, scene.arm, caps, 6, 1e-9, 3, 2);
    ASSERT_EQ(a.size(), 6u);
    ASSERT_EQ(b.size(), 6u);
    OracleOptions o;
    o.stop_at_collision = false;
    o.tolerance_abs = 1e-14;
    for (std::size_t k = 0; k < a.size(); ++k) {
      for (std::size_t i = 0; i < a[k].sections.size(); ++i) {
        EXPECT_EQ(a[k].sections[i].s, b[k].sections[i].s);
        EXPECT_EQ(a[k].sections[i].kappa, b[k].sections[i].kappa);
      }
      const OracleResult r = oracle.evaluate(a[k], caps, o);
      EXPECT_EQ(r.verdict, k < 3 ? Verdict::free : Verdict::collide) << k;
      EXPECT_LE(std::abs(r.clearance_lo), band * (1 + 1e-6)) << k;
      EXPECT_LE(std::abs(r.clearance_hi), band * (1 + 1e-6)) << k;
    }
  }
}

TEST(ConfigurationSetSpec, ParsesAndRejects) {
  const ConfigurationSetSpec r = parse_configuration_set("random:10000");
  EXPECT_EQ(r.kind, ConfigurationSetSpec::Kind::random);
  EXPECT_EQ(r.count, 10000u);
  EXPECT_EQ(r.name, "random10000");
  const ConfigurationSetSpec n = parse_configuration_set("near:2000:1e-3");
  EXPECT_EQ(n.kind, ConfigurationSetSpec::Kind::near);
  EXPECT_EQ(n.count, 2000u);
  EXPECT_DOUBLE_EQ(n.band, 1e-3);
  EXPECT_EQ(n.name, "near2000-1e-3");
  for (const char* bad : {"random", "random:", "random:0", "random:-3", "random:1x", "near:10", "near:10:0",
                          "near:10:2", "near:10:x", "grid:10"})
    EXPECT_THROW(parse_configuration_set(bad), InputError) << bad;
}

}  // namespace
}  // namespace cdecom
