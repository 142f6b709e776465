// clearance_above (query/clearance_above.h): the early-exit "is the clearance above t?" must agree
// exactly with distance() > t, at the distance itself and one ulp either side, for both cap models,
// both traversals, open triangle soups and a closed object (containment), and bad thresholds.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "cdecom/error.h"
#include "cdecom/mesh/procedural.h"
#include "cdecom/query/clearance_above.h"
#include "query_test_util.h"

using namespace cdecom;
using namespace cdecom::testing;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Every threshold that can split the answer: the distance, its neighbours, zero, ε, and far ones.
void expect_agrees(const PreparedArm& arm, const ExactObject& o, const QueryOptions& opt, int c) {
  const double d = distance(arm, o, opt).distance;
  const double eps = contact_tolerance(arm, o);
  const double ts[] = {d, std::nextafter(d, -kInf), std::nextafter(d, kInf), 0.5 * d, 2 * d + 1e-3, 0.0, eps,
                       std::nextafter(eps, kInf), -1.0, kInf};
  for (const double t : ts)
    EXPECT_EQ(clearance_above(arm, o, t, opt), d > t)
        << "case " << c << " t " << t << " distance " << d << " caps " << to_string(arm.caps) << " brute "
        << (opt.traversal == Traversal::brute_force);
}

}  // namespace

TEST(ClearanceAbove, AgreesWithDistanceOnRandomSoups) {
  std::mt19937_64 rng(1717);
  const CapModel both[] = {CapModel::flat, CapModel::round};
  int free = 0, hit = 0;
  for (int c = 0; c < cases(1500); ++c) {
    const Arm arm = random_arm(rng);
    const ExactObject o = prepare_object(random_triangles_near(rng, arm, 1 + c % 12, 0.12));
    const PreparedArm p = prepare_arm(arm, both[c % 2]);
    for (const Traversal tr : {Traversal::bvh, Traversal::brute_force}) {
      QueryOptions opt;
      opt.traversal = tr;
      expect_agrees(p, o, opt, c);
    }
    (distance(p, o).collision ? hit : free) += 1;
  }
  // Both answers must be exercised, or the agreement says little.
  EXPECT_GT(hit, cases(1500) / 10);
  EXPECT_GT(free, cases(1500) / 10);
}

TEST(ClearanceAbove, ClosedObjectContainment) {
  // A closed sphere around random arms: the base inside means distance 0, so never above t ≥ 0.
  std::mt19937_64 rng(1718);
  const ExactObject sphere = prepare_object(make_sphere_with_triangles(Vec3(0, 0, 0), 0.6, 500));
  int inside = 0;
  for (int c = 0; c < cases(300); ++c) {
    Arm arm = random_arm(rng);
    arm.base.translation() *= 1.5;
    const PreparedArm p = prepare_arm(arm, c % 2 ? CapModel::round : CapModel::flat);
    for (const bool containment : {true, false}) {
      QueryOptions opt;
      opt.containment = containment;
      expect_agrees(p, sphere, opt, c);
    }
    inside += arm.base.translation().norm() < 0.55;
  }
  EXPECT_GT(inside, 0);
}

TEST(ClearanceAbove, EmptyObjectAndBadThreshold) {
  std::mt19937_64 rng(1719);
  const PreparedArm p = prepare_arm(random_arm(rng), CapModel::round);
  const ExactObject empty = prepare_object(TriangleMesh{});
  EXPECT_TRUE(clearance_above(p, empty, 1e9));
  EXPECT_FALSE(clearance_above(p, empty, kInf));  // distance is +inf, not above it
  EXPECT_THROW(clearance_above(p, empty, std::nan("")), InputError);
}
