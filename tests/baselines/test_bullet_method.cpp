// bullet-gimpact:N: zero margins on every shape, agreement with exact on clear cases, fewer
// disagreements on near-contact cases as N grows, and clear errors for bad names.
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

TEST(BulletGImpactMethod, AgreesWithExactOnClearCases) {
  for (const CapModel caps : {CapModel::flat, CapModel::round}) {
    auto bullet = make_method("bullet-gimpact:2000", caps);
    auto exact = make_method("exact", caps);
    EXPECT_EQ(bullet->name(), "bullet-gimpact:2000");
    const Arm arm = octarm();
    for (auto* m : {bullet.get(), exact.get()}) {
      m->prepare(far_object());
      m->set_configuration(arm);
      EXPECT_FALSE(m->collide()) << m->name() << " far";
      m->prepare(crossing_box(arm));
      m->set_configuration(arm);
      EXPECT_TRUE(m->collide()) << m->name() << " crossing";
    }
    EXPECT_FALSE(bullet->distance().has_value());
    EXPECT_GT(bullet->model_bytes(), 0u);
    EXPECT_GT(bullet->object_bytes(), 0u);
  }
}

TEST(BulletGImpactMethod, NearContactDisagreementsShrinkWithResolution) {
  const std::vector<Case> cases = near_contact_cases(150, 0.004, 7);
  auto exact = make_method("exact", CapModel::flat);
  int hits = 0;
  auto coarse = make_method("bullet-gimpact:100", CapModel::flat);
  auto fine = make_method("bullet-gimpact:4000", CapModel::flat);
  const int d_coarse = disagreements(*coarse, *exact, cases, &hits);
  const int d_fine = disagreements(*fine, *exact, cases);
  std::cout << "bullet-gimpact near contact (" << cases.size() << " cases, " << hits << " colliding): "
            << d_coarse << " disagreements at N=100, " << d_fine << " at N=4000\n";
  EXPECT_GT(hits, 30);                 // the set really straddles contact
  EXPECT_GT(hits, static_cast<int>(cases.size()) - 120);
  EXPECT_GT(d_coarse, 0);              // a coarse inscribed mesh misses shallow contacts
  EXPECT_LT(d_fine, d_coarse);
  EXPECT_LE(d_fine, static_cast<int>(cases.size()) / 10);
}

TEST(BulletGImpactMethod, BadNamesGiveInputErrors) {
  EXPECT_THROW(make_method("bullet-gimpact", CapModel::flat), InputError);
  EXPECT_THROW(make_method("bullet-gimpact:10", CapModel::flat), InputError);
  EXPECT_THROW(make_method("bullet-gimpact:x", CapModel::flat), InputError);
  try {
    make_method("bullet-gimpact", CapModel::flat);
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bullet-gimpact:2000"), std::string::npos) << e.what();
  }
  try {
    make_method("no-such-method", CapModel::flat);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bullet-gimpact:N"), std::string::npos) << e.what();
  }
}

// A known effect to show, not hide: the mesh pair only meets where surfaces cross, so an arm
// wholly inside a closed object is reported free while exact (containment counts) collides.
TEST(BulletGImpactMethod, MissesAnArmWhollyInsideAClosedObject) {
  const TriangleMesh big = make_box(Vec3(-2, -2, -2), Vec3(2, 2, 2));
  auto m = make_method("bullet-gimpact:2000", CapModel::flat);
  auto exact = make_method("exact", CapModel::flat);
  for (auto* x : {m.get(), exact.get()}) {
    x->prepare(big);
    x->set_configuration(octarm());
  }
  EXPECT_TRUE(exact->collide());
  EXPECT_FALSE(m->collide());
}
