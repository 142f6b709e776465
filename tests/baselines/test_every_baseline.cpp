// What every approximate method must do alike, run for each of them: agree with exact on clear
// cases (far apart, deep overlap), both cap models; for the tessellated arms, converge on
// near-contact cases; show the surfaces-only limitation (an arm
// wholly inside a closed object is missed, where exact reports containment); reject bad names.
#include <gtest/gtest.h>

#include <iostream>

#include "baseline_scenes.h"
#include "cdecom/error.h"

using namespace cdecom;
using namespace cdecom::test;

namespace {

struct Baseline {
  const char* family;  // the name without its resolution
  const char* spec;    // a usable resolution
  const char* too_small;
  bool has_distance;
};

const Baseline kBaselines[] = {
    {"fcl-mesh", "fcl-mesh:2000", "fcl-mesh:23", true},
    {"fcl-capsules", "fcl-capsules:8", "fcl-capsules:0", true},
    {"bullet-gimpact", "bullet-gimpact:2000", "bullet-gimpact:10", false},
    {"ode-opcode", "ode-opcode:2000", "ode-opcode:10", false},
    {"cgal-points", "cgal-points:2000", "cgal-points:3", true},
};

class EveryBaseline : public ::testing::TestWithParam<Baseline> {};

std::string message_of(const std::string& spec) {
  try {
    make_method(spec, CapModel::flat);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << spec << ": no error";
  return "";
}

}  // namespace

TEST_P(EveryBaseline, AgreesWithExactOnClearCases) {
  const Baseline& b = GetParam();
  for (const CapModel caps : {CapModel::flat, CapModel::round}) {
    auto method = make_method(b.spec, caps);
    auto exact = make_method("exact", caps);
    EXPECT_EQ(method->name(), b.spec);
    const Arm arm = octarm();
    for (auto* m : {method.get(), exact.get()}) {
      m->prepare(far_object());
      m->set_configuration(arm);
      EXPECT_FALSE(m->collide()) << m->name() << " far";
      if (m->distance()) {
        EXPECT_GT(*m->distance(), 1.0) << m->name();
      }
      m->prepare(crossing_box(arm));
      m->set_configuration(arm);
      EXPECT_TRUE(m->collide()) << m->name() << " crossing";
      if (m->distance()) {
        EXPECT_EQ(*m->distance(), 0.0) << m->name();
      }
    }
    EXPECT_EQ(method->distance().has_value(), b.has_distance);
    EXPECT_GT(method->model_bytes(), 0u);
    EXPECT_GT(method->object_bytes(), 0u);
  }
}

// A known effect to show, not hide: these methods see surfaces only.
TEST_P(EveryBaseline, MissesAnArmWhollyInsideAClosedObject) {
  const TriangleMesh big = make_box(Vec3(-2, -2, -2), Vec3(2, 2, 2));
  auto m = make_method(GetParam().spec, CapModel::flat);
  auto exact = make_method("exact", CapModel::flat);
  for (auto* x : {m.get(), exact.get()}) {
    x->prepare(big);
    x->set_configuration(octarm());
  }
  EXPECT_TRUE(exact->collide());
  EXPECT_FALSE(m->collide());
  if (m->distance()) {
    EXPECT_GT(*m->distance(), 1.0);
  }
}

TEST_P(EveryBaseline, BadNamesGiveInputErrors) {
  const Baseline& b = GetParam();
  const std::string family = b.family;
  EXPECT_NE(message_of(family).find(family), std::string::npos);          // no resolution
  EXPECT_NE(message_of(b.too_small).find(b.too_small), std::string::npos);  // too coarse to be a model
  EXPECT_NE(message_of(family + ":x").find("positive integer"), std::string::npos);
  EXPECT_NE(message_of(family + ":-5").find("positive integer"), std::string::npos);
  EXPECT_NE(message_of("no-such-method").find(family + ":"), std::string::npos);  // listed as known
}

INSTANTIATE_TEST_SUITE_P(Baselines, EveryBaseline, ::testing::ValuesIn(kBaselines),
                         [](const ::testing::TestParamInfo<Baseline>& info) {
                           std::string n = info.param.family;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

// The tessellated-arm methods: an inscribed coarse mesh misses shallow contacts, a fine one
// agrees with exact on nearly all of 150 cases placed within ±4 mm of the tube.
class MeshBaseline : public ::testing::TestWithParam<const char*> {};

TEST_P(MeshBaseline, NearContactDisagreementsShrinkWithResolution) {
  const std::string family = GetParam();
  const std::vector<Case> cases = near_contact_cases(150, 0.004, 7);
  auto exact = make_method("exact", CapModel::flat);
  auto coarse = make_method(family + ":100", CapModel::flat);
  auto fine = make_method(family + ":4000", CapModel::flat);
  int hits = 0;
  const int d_coarse = disagreements(*coarse, *exact, cases, &hits);
  const int d_fine = disagreements(*fine, *exact, cases);
  std::cout << family << " near contact (" << cases.size() << " cases, " << hits << " colliding): " << d_coarse
            << " disagreements at N=100, " << d_fine << " at N=4000\n";
  EXPECT_GT(hits, 30);  // the set really straddles contact
  EXPECT_GT(hits, static_cast<int>(cases.size()) - 120);
  EXPECT_GT(d_coarse, 0);
  EXPECT_LT(d_fine, d_coarse);
  EXPECT_LE(d_fine, static_cast<int>(cases.size()) / 10);
}

INSTANTIATE_TEST_SUITE_P(Baselines, MeshBaseline, ::testing::Values("fcl-mesh", "bullet-gimpact", "ode-opcode"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });
