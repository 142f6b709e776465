// bullet-gimpact:N: double precision and zero margins on every shape, rebuilt arms included. What
// every baseline shares (clear cases, near contact, bad names) is in test_every_baseline.cpp.
#include <gtest/gtest.h>

#include <btBulletCollisionCommon.h>
#include <BulletCollision/Gimpact/btGImpactShape.h>

#include <iostream>

#include "baseline_scenes.h"
#include "bullet_gimpact_method.h"
#include "cdecom/error.h"

using namespace cdecom;
using namespace cdecom::test;

namespace {

void expect_zero_margins(const btGImpactMeshShape* shape) {
  ASSERT_NE(shape, nullptr);
  EXPECT_EQ(shape->getMargin(), 0.0);
  ASSERT_GT(shape->getMeshPartCount(), 0);
  for (int i = 0; i < shape->getMeshPartCount(); ++i) {
    EXPECT_EQ(shape->getMeshPart(i)->getMargin(), 0.0);
    EXPECT_GT(shape->getMeshPart(i)->getBoxSet()->getNodeCount(), 0);  // updateBound built the tree
  }
}

}  // namespace

TEST(BulletGImpactMethod, IsDoublePrecisionWithZeroMargins) {
  static_assert(sizeof(btScalar) == sizeof(double), "Bullet must be the double-precision build");
  BulletGImpactMethod m(2000, CapModel::flat);
  m.prepare(crossing_box(octarm()));
  m.set_configuration(octarm());
  expect_zero_margins(m.object_shape());
  expect_zero_margins(m.arm_shape());
  // Rebuilt per configuration: the new arm shape has zero margins too.
  Arm other = octarm();
  other.sections[1].kappa = 2.0;
  m.set_configuration(other);
  expect_zero_margins(m.arm_shape());
}

