// ode-opcode:N: the ODE found is double precision with OPCODE as its trimesh collider (its
// configuration string is printed), agreement with exact on clear cases, fewer disagreements on
// near-contact cases as N grows, and clear errors for bad names.
#include <gtest/gtest.h>

#include <ode/ode.h>

#include <iostream>

#include "baseline_scenes.h"
#include "cdecom/error.h"
#include "ode_opcode_method.h"

using namespace cdecom;
using namespace cdecom::test;

TEST(OdeOpcodeMethod, TrimeshColliderIsOpcodeInDoublePrecision) {
  const std::string config = ode_configuration();
  std::cout << "ODE configuration: " << config << "\n";
  RecordProperty("ode_configuration", config);
  EXPECT_TRUE(dCheckConfiguration("ODE_EXT_trimesh")) << config;
  EXPECT_TRUE(dCheckConfiguration("ODE_EXT_opcode")) << config;
  EXPECT_FALSE(dCheckConfiguration("ODE_EXT_gimpact")) << "this ODE collides trimeshes with GIMPACT: " << config;
  EXPECT_TRUE(dCheckConfiguration("ODE_double_precision")) << config;  // dGeomTriMeshDataBuildDouble's data is dReal
  EXPECT_EQ(sizeof(dReal), sizeof(double));
}

TEST(OdeOpcodeMethod, AgreesWithExactOnClearCases) {
  for (const CapModel caps : {CapModel::flat, CapModel::round}) {
    auto ode = make_method("ode-opcode:2000", caps);
    auto exact = make_method("exact", caps);
    EXPECT_EQ(ode->name(), "ode-opcode:2000");
    const Arm arm = octarm();
    for (auto* m : {ode.get(), exact.get()}) {
      m->prepare(far_object());
      m->set_configuration(arm);
      EXPECT_FALSE(m->collide()) << m->name() << " far";
      m->prepare(crossing_box(arm));
      m->set_configuration(arm);
      EXPECT_TRUE(m->collide()) << m->name() << " crossing";
    }
    EXPECT_FALSE(ode->distance().has_value());
    EXPECT_GT(ode->model_bytes(), 0u);
    EXPECT_GT(ode->object_bytes(), 0u);
  }
}

TEST(OdeOpcodeMethod, NearContactDisagreementsShrinkWithResolution) {
  const std::vector<Case> cases = near_contact_cases(150, 0.004, 7);
  auto exact = make_method("exact", CapModel::flat);
  int hits = 0;
  auto coarse = make_method("ode-opcode:100", CapModel::flat);
  auto fine = make_method("ode-opcode:4000", CapModel::flat);
  const int d_coarse = disagreements(*coarse, *exact, cases, &hits);
  const int d_fine = disagreements(*fine, *exact, cases);
  std::cout << "ode-opcode near contact (" << cases.size() << " cases, " << hits << " colliding): " << d_coarse
            << " disagreements at N=100, " << d_fine << " at N=4000\n";
  EXPECT_GT(hits, 30);  // the set really straddles contact
  EXPECT_GT(hits, static_cast<int>(cases.size()) - 120);
  EXPECT_GT(d_coarse, 0);  // a coarse inscribed mesh misses shallow contacts
  EXPECT_LT(d_fine, d_coarse);
  EXPECT_LE(d_fine, static_cast<int>(cases.size()) / 10);
}

TEST(OdeOpcodeMethod, BadNamesGiveInputErrors) {
  EXPECT_THROW(make_method("ode-opcode", CapModel::flat), InputError);
  EXPECT_THROW(make_method("ode-opcode:23", CapModel::flat), InputError);
  EXPECT_THROW(make_method("ode-opcode:-5", CapModel::flat), InputError);
  try {
    make_method("ode-opcode:10", CapModel::flat);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("24"), std::string::npos) << e.what();
  }
  try {
    make_method("no-such-method", CapModel::flat);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ode-opcode:N"), std::string::npos) << e.what();
  }
}

// A known effect to show, not hide: the mesh pair only meets where surfaces cross, so an arm
// wholly inside a closed object is reported free while exact (containment counts) collides.
TEST(OdeOpcodeMethod, MissesAnArmWhollyInsideAClosedObject) {
  const TriangleMesh big = make_box(Vec3(-2, -2, -2), Vec3(2, 2, 2));
  auto m = make_method("ode-opcode:2000", CapModel::flat);
  auto exact = make_method("exact", CapModel::flat);
  for (auto* x : {m.get(), exact.get()}) {
    x->prepare(big);
    x->set_configuration(octarm());
  }
  EXPECT_TRUE(exact->collide());
  EXPECT_FALSE(m->collide());
}
