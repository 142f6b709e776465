// What every approximate method must do alike, run for each of them: agree with exact on clear
// cases (far apart, deep overlap), both cap models; for the tessellated arms, converge on
// near-contact cases; show the surfaces-only limitation (an arm
// wholly inside a closed object is missed, where exact reports containment); reject bad names.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

#include "baseline_scenes.h"
#include "cdecom/error.h"
#include "cdecom/methods/arm_tessellation.h"

using namespace cdecom;
using namespace cdecom::test;

namespace {

struct Baseline {
  const char* family;  // the name without its resolution
  const char* spec;    // a usable resolution
  const char* too_small;
  bool has_distance;
  bool surfaces_only = true;  // false: a closed object's interior counts (voxels fill it)
};

const Baseline kBaselines[] = {
    {"fcl-mesh", "fcl-mesh:2000", "fcl-mesh:23", true},
    {"fcl-capsules", "fcl-capsules:8", "fcl-capsules:0", true},
    {"bullet-gimpact", "bullet-gimpact:2000", "bullet-gimpact:10", false},
    {"ode-opcode", "ode-opcode:2000", "ode-opcode:10", false},
    {"cgal-points", "cgal-points:2000", "cgal-points:3", true},
    {"fcl-octree", "fcl-octree:10:8", "fcl-octree:0", true, false},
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

// A known effect to show, not hide: these methods see surfaces only (the octree's voxels fill a
// closed object, so it sees the arm inside).
TEST_P(EveryBaseline, MissesAnArmWhollyInsideAClosedObjectUnlessItFillsIt) {
  const TriangleMesh big = make_box(Vec3(-2, -2, -2), Vec3(2, 2, 2));
  auto m = make_method(GetParam().spec, CapModel::flat);
  auto exact = make_method("exact", CapModel::flat);
  for (auto* x : {m.get(), exact.get()}) {
    x->prepare(big);
    x->set_configuration(octarm());
  }
  EXPECT_TRUE(exact->collide());
  EXPECT_EQ(m->collide(), !GetParam().surfaces_only);
  if (m->distance()) {
    if (GetParam().surfaces_only) {
      EXPECT_GT(*m->distance(), 1.0);
    } else {
      EXPECT_EQ(*m->distance(), 0.0);
    }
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
// agrees with exact on all of 150 cases placed within ±4 mm of the tube but those within its own
// error of contact. A parameter is a family with any options after it ("fcl-mesh:refit"); the
// resolution is put after the family ("fcl-mesh:100:refit").
class MeshBaseline : public ::testing::TestWithParam<const char*> {};

namespace {

std::string with_resolution(const std::string& variant, int n) {
  const std::size_t colon = variant.find(':');
  if (colon == std::string::npos) return variant + ":" + std::to_string(n);
  return variant.substr(0, colon) + ":" + std::to_string(n) + variant.substr(colon);
}

// The sections of octarm() with the ranges near_contact_cases draws from, so that every variant
// fixes the same tessellation layout (from length_max) whatever configuration it sees first.
ArmDescription near_contact_description() {
  ArmDescription d;
  for (const Section& s : octarm().sections) d.sections.push_back({s.w, 0.2, 0.35, 6.0});
  return d;
}

// baselines/README.md's bounds for a configuration: contacts shallower than e_in are missed,
// separations below e_out may be reported as contacts.
struct TessellationError {
  double e_in = 0, e_out = 0;
};

TessellationError tessellation_error(const Arm& arm, const TessellationLayout& layout) {
  TessellationError e;
  for (std::size_t i = 0; i < arm.sections.size(); ++i) {
    const Section& s = arm.sections[i];
    const double k = std::abs(s.kappa), delta = s.s / layout.rings[i];
    const double h = k > 0 ? (1 - std::cos(k * delta / 2)) / k : 0.0;  // sagitta of a ring spacing
    e.e_in = std::max(e.e_in, s.w * (1 - std::cos(std::acos(-1.0) / layout.segments)) + (1 + k * s.w) * h);
    e.e_out = std::max(e.e_out, (1 - k * s.w) * h);
  }
  return e;
}

}  // namespace

TEST_P(MeshBaseline, NearContactDisagreementsShrinkWithResolution) {
  const std::string variant = GetParam();
  const std::vector<Case> cases = near_contact_cases(150, 0.004, 7);
  const ArmDescription description = near_contact_description();
  auto exact = make_method("exact", CapModel::flat);
  auto coarse = make_method(with_resolution(variant, 100), CapModel::flat);
  auto fine = make_method(with_resolution(variant, 4000), CapModel::flat);
  for (auto* m : {exact.get(), coarse.get(), fine.get()}) m->prepare_arm(description);
  const TessellationLayout fine_layout = tessellation_layout(description, CapModel::flat, 4000);
  int hits = 0, d_coarse = 0, d_fine = 0;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const Case& c = cases[k];
    for (auto* m : {exact.get(), coarse.get(), fine.get()}) {
      m->prepare(c.object);
      m->set_configuration(c.arm);
    }
    const bool truth = exact->collide(), f = fine->collide();
    hits += truth;
    d_coarse += coarse->collide() != truth;
    if (f == truth) continue;
    ++d_fine;
    // A fine disagreement must lie within the tessellation's error of contact: a miss of a contact
    // shallower than e_in (the arm thinned by e_in is free), or a false contact closer than e_out.
    const TessellationError e = tessellation_error(c.arm, fine_layout);
    if (truth) {
      Arm thinned = c.arm;
      for (Section& s : thinned.sections) s.w -= e.e_in;
      exact->set_configuration(thinned);
      EXPECT_FALSE(exact->collide()) << "case " << k << ": a contact deeper than e_in = " << e.e_in << " missed";
    } else {
      EXPECT_LE(*exact->distance(), e.e_out) << "case " << k << ": a false contact beyond e_out";
    }
    std::cout << "  N=4000 disagrees on case " << k << " (exact " << (truth ? "collides" : "free")
              << "; e_in " << e.e_in << ", e_out " << e.e_out << ")\n";
  }
  std::cout << variant << " near contact (" << cases.size() << " cases, " << hits << " colliding): " << d_coarse
            << " disagreements at N=100, " << d_fine << " at N=4000 (" << fine_layout.segments << " segments around)\n";
  // Measured: 76 of 150 collide; 39 disagreements at N=100, 3 at N=4000 (cases 92, 142, 147, all
  // misses of contacts shallower than e_in ≈ 0.14 mm). 0 is not expected at N=4000: e_in / 8 mm of
  // the ±4 mm band, on the colliding side, is ≈ 1.8 %, i.e. ~2.6 of 150 cases. Every family alike:
  // the arm mesh is the same.
  EXPECT_GE(hits, 60);  // the set straddles contact: both sides well populated
  EXPECT_LE(hits, static_cast<int>(cases.size()) - 60);
  EXPECT_GE(d_coarse, 30);  // N = 100 cuts mm inside: a large part of the band
  EXPECT_GT(d_coarse, d_fine);
  EXPECT_LE(d_fine, 3);
}

// Tessellated families; a variant with options is added as "family:options" (e.g. "fcl-mesh:refit").
INSTANTIATE_TEST_SUITE_P(Baselines, MeshBaseline, ::testing::Values("fcl-mesh", "bullet-gimpact", "ode-opcode"),
                         [](const ::testing::TestParamInfo<const char*>& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (c == '-' || c == ':') c = '_';
                           return n;
                         });
