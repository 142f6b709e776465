// ode-opcode:N: the ODE found is double precision with OPCODE as its trimesh collider (its
// configuration string is printed). What every baseline shares is in test_every_baseline.cpp.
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

