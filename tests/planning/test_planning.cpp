// The planning layer (planning/, motion-and-planning.md §5): the state space's ranges, the
// validity checker against the exact query, path certification against a dense reference, the
// certified validator refusing a motion OMPL's discrete validator accepts, and seeded planning.
#include <gtest/gtest.h>

#include <random>

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>

#include <filesystem>
#include <random>

#include "cdecom/error.h"
#include "cdecom/io/configuration_table.h"
#include "cdecom/kinematics/forward.h"
#include "cdecom/io/random_configurations.h"
#include "cdecom/io/scene.h"
#include "cdecom/query/self_collision.h"
#include "cdecom/planning/arm_state_space.h"
#include "cdecom/planning/path_certification.h"
#include "cdecom/planning/planning_context.h"

using namespace cdecom;
using namespace cdecom::planning;

namespace {

Scene scene(const std::string& name) { return load_scene(std::string(CDECOM_DATASETS) + "/scenes/" + name + ".json"); }

Arm arm_of(const Scene& s, std::initializer_list<double> v) {
  Arm q;
  auto it = v.begin();
  for (const SectionShape& sh : s.arm.sections) {
    const double k = *it++, len = *it++, phi = *it++;
    q.sections.push_back(Section{k, len, phi, sh.radius});
  }
  return q;
}

Arm lerp(const Arm& a, const Arm& b, double t) {
  Arm q = a;
  for (std::size_t i = 0; i < q.sections.size(); ++i) {
    q.sections[i].kappa += t * (b.sections[i].kappa - a.sections[i].kappa);
    q.sections[i].s += t * (b.sections[i].s - a.sections[i].s);
    q.sections[i].phi += t * (b.sections[i].phi - a.sections[i].phi);
  }
  return q;
}

// The straight arm stands at x = y = 0, clear of everything in the thin scene. Bent by kappa1 = 3
// with straight distal sections, it leans out to a tip radius of about 0.48 m at z about 0.54; turning
// phi1 from 1.27 to 1.87 rad swings it across the 1 mm wire at (0, 0.30) (polar angle pi/2), clear
// of the plates and the other wires at both ends.
Arm straight(const Scene& s) { return arm_of(s, {0, 0.3, 0, 0, 0.25, 0, 0, 0.2, 0}); }
Arm bent(const Scene& s, double phi1) { return arm_of(s, {3.0, 0.3, phi1, 0, 0.25, 0, 0, 0.2, 0}); }

}  // namespace

TEST(ArmStateSpace, RangesFromTheArmAndRoundTrip) {
  const Scene s = scene("thin");
  auto space = make_arm_state_space(s.arm);
  ASSERT_EQ(space->getDimension(), 9u);
  const auto& b = space->getBounds();
  EXPECT_EQ(b.low[0], -8);
  EXPECT_EQ(b.high[3], 10);
  EXPECT_EQ(b.low[4], 0.20);
  EXPECT_EQ(b.high[7], 0.30);
  EXPECT_NEAR(b.high[8], std::acos(-1.0), 0);
  const Arm q = arm_of(s, {1, 0.3, 0.5, -2, 0.25, -1, 3, 0.2, 2});
  ompl::base::ScopedState<> st(space);
  arm_to_state(q, st.get());
  const Arm back = state_to_arm(st.get(), s.arm);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(back.sections[i].kappa, q.sections[i].kappa);
    EXPECT_EQ(back.sections[i].s, q.sections[i].s);
    EXPECT_EQ(back.sections[i].phi, q.sections[i].phi);
    EXPECT_EQ(back.sections[i].w, s.arm.sections[i].radius);
  }
  EXPECT_THROW(require_in_bounds(arm_of(s, {9, 0.3, 0, 0, 0.25, 0, 0, 0.2, 0}), *space, "start"), InputError);
  ArmDescription no_ranges;
  no_ranges.sections.push_back(SectionShape{0.05, {}, {}, {}});
  EXPECT_THROW(make_arm_state_space(no_ranges), InputError);
}

// The checker over exact agrees with the exact query, and gives the exact clearance.
TEST(MethodValidityChecker, AgreesWithTheExactQuery) {
  const Scene s = scene("shelf");
  auto ctx = make_planning_context(s, "exact", "certified", CapModel::flat);
  const auto& si = ctx->setup->getSpaceInformation();
  ompl::base::ScopedState<> st(ctx->space);
  int valid = 0;
  for (const Arm& q : random_configurations(s.arm, 200, 5)) {
    arm_to_state(q, st.get());
    const ArmMeshDistance d = distance(q, CapModel::flat, ctx->exact);
    EXPECT_EQ(si->isValid(st.get()), !d.collision);
    EXPECT_EQ(si->getStateValidityChecker()->clearance(st.get()), d.distance);
    valid += !d.collision;
  }
  EXPECT_GT(valid, 0);
  EXPECT_LT(valid, 200);
  EXPECT_EQ(ctx->counters->state_checks, 200u);  // isValid counted, clearance not (checks.h)
}

// A planted colliding edge: free at both ends, across a wire of radius 1 mm in between. The certificate
// rejects it with a witness where the arm touches the plate; a dense reference (2,001 exact
// states) agrees that the edge collides; a free edge before it is accepted.
TEST(PathCertification, RejectsAnEdgeAcrossAThinWire) {
  const Scene s = scene("thin");
  const ExactObject object = prepare_object(s.object);
  const Arm a = bent(s, 1.27), b = bent(s, 1.87);
  ASSERT_FALSE(collide(a, CapModel::flat, object));
  ASSERT_FALSE(collide(b, CapModel::flat, object));
  bool reference_hit = false;
  for (int k = 0; k <= 2000 && !reference_hit; ++k) reference_hit = collide(lerp(a, b, k / 2000.0), CapModel::flat, object);
  ASSERT_TRUE(reference_hit) << "the planted edge must cross the plate";
  const Arm a2 = bent(s, 1.17);  // a free swing first: edge 0 free, edge 1 across the wire
  const PathCertificate c = certify_path({a2, a, b}, CapModel::flat, object);
  EXPECT_FALSE(c.correct);
  EXPECT_EQ(c.edges, 2u);
  EXPECT_EQ(c.colliding_edges, 1u);
  EXPECT_EQ(c.first_colliding_edge, 1);
  ASSERT_GE(c.witness_tau, 0.0);
  EXPECT_LE(c.witness_tau, 1.0);
  EXPECT_TRUE(distance(lerp(a, b, c.witness_tau), CapModel::flat, object).collision);
  // The free edge alone is certified, with a positive clearance bound below the ends' clearances.
  const PathCertificate free = certify_path({a2, a}, CapModel::flat, object);
  EXPECT_TRUE(free.correct);
  EXPECT_GT(free.clearance_bound, 0);
  EXPECT_LE(free.clearance_bound, distance(a, CapModel::flat, object).distance);
  // A one-state path is its state's verdict.
  EXPECT_TRUE(certify_path({a}, CapModel::flat, object).correct);
}

// OMPL's discrete validator at a coarse resolution accepts the planted edge (0.05 of the space's
// extent, 1.84, exceeds the edge's length 0.6: only the two free ends are checked); the certified validator refuses it, and the dense reference above says it collides.
TEST(MotionValidators, CertifiedRefusesWhatCoarseDiscreteAccepts) {
  const Scene s = scene("thin");
  auto discrete = make_planning_context(s, "exact", "ompl-discrete:0.05", CapModel::flat);
  auto certified = make_planning_context(s, "exact", "certified", CapModel::flat);
  ompl::base::ScopedState<> qa(discrete->space), qb(discrete->space);
  arm_to_state(bent(s, 1.27), qa.get());
  arm_to_state(bent(s, 1.87), qb.get());
  discrete->setup->getSpaceInformation()->setup();
  certified->setup->getSpaceInformation()->setup();
  EXPECT_TRUE(discrete->setup->getSpaceInformation()->checkMotion(qa.get(), qb.get()));
  EXPECT_FALSE(certified->setup->getSpaceInformation()->checkMotion(qa.get(), qb.get()));
  std::pair<ompl::base::State*, double> last(certified->setup->getSpaceInformation()->allocState(), -1.0);
  EXPECT_FALSE(certified->setup->getSpaceInformation()->getMotionValidator()->checkMotion(qa.get(), qb.get(), last));
  EXPECT_GE(last.second, 0.0);
  EXPECT_LT(last.second, 1.0);
  // The last valid state is certified reachable: the motion to it is free.
  EXPECT_TRUE(certify_path({bent(s, 1.27), state_to_arm(last.first, s.arm)}, CapModel::flat, certified->exact).correct);
  certified->setup->getSpaceInformation()->freeState(last.first);
}

TEST(PlanningContext, BadSpecsAreInputErrors) {
  const Scene s = scene("thin");
  EXPECT_THROW(make_planning_context(s, "fcl-capsules:16", "certified", CapModel::flat), InputError);
  EXPECT_THROW(make_planning_context(s, "exact", "ompl-discrete:0", CapModel::flat), InputError);
  EXPECT_THROW(make_planning_context(s, "exact", "ompl-discrete:2", CapModel::flat), InputError);
  EXPECT_THROW(make_planning_context(s, "exact", "discrete:0.01", CapModel::flat), InputError);
  EXPECT_THROW(make_planning_context(s, "nonsense", "ompl-discrete:0.01", CapModel::flat), InputError);
  EXPECT_THROW(make_planner("RRT", nullptr), InputError);
  auto ctx = make_planning_context(s, "exact", "certified", CapModel::flat);
  // A start through the front plate (the reference says it collides).
  const Arm hit = arm_of(s, {5.0, 0.3, 0, 0, 0.25, 0, 0, 0.2, 0});
  ASSERT_TRUE(collide(hit, CapModel::flat, ctx->exact));
  EXPECT_THROW((void)ctx->set_problem(hit, straight(s)), InputError);
  EXPECT_THROW((void)ctx->set_problem(straight(s), hit), InputError);
  // The reference decides what is bad input, whatever the method under test.
  auto capsules = make_planning_context(s, "fcl-capsules:16", "ompl-discrete:0.01", CapModel::flat);
  EXPECT_THROW((void)capsules->set_problem(hit, straight(s)), InputError);
}

// A stored problem is free by the exact reference; the 10 mm octree's conservative model puts the
// goal of shelf reach-low row 2 inside its obstacles (found by the full planning profile). That is
// the method's result, not bad input: set_problem says which end it rejects.
TEST(PlanningContext, ConservativeMethodRejectingAnEndIsAResult) {
  const Scene s = scene("shelf");
  const std::string prefix = std::string(CDECOM_DATASETS) + "/problems/shelf.reach-low";
  const auto starts = load_configuration_table(prefix + ".start.csv", s.arm, CapModel::flat);
  const auto goals = load_configuration_table(prefix + ".goal.csv", s.arm, CapModel::flat);
  ASSERT_GE(goals.size(), 2u);
  Arm start, goal;
  start.sections = starts[1].sections;
  goal.sections = goals[1].sections;
  using E = PlanningContext::Endpoints;
  EXPECT_EQ(make_planning_context(s, "exact", "certified", CapModel::flat)->set_problem(start, goal), E::accepted);
  auto octree = make_planning_context(s, "fcl-octree:10:16", "ompl-discrete:0.01", CapModel::flat);
  EXPECT_EQ(octree->set_problem(start, goal), E::goal_rejected);
  EXPECT_EQ(octree->set_problem(goal, start), E::start_rejected);
  EXPECT_EQ(make_planning_context(s, "fcl-octree:5:16", "ompl-discrete:0.01", CapModel::flat)->set_problem(start, goal),
            E::accepted);
}

// With self-collision on, a state whose sections meet is invalid for every method (the exact self
// query decides it), a path through it is not certified and says why; off, the same state is valid.
TEST(PlanningChecks, SelfCollisionMakesAFoldedArmInvalid) {
  const Scene s = scene("thin");
  const ExactObject object = prepare_object(s.object);
  // The first seeded configuration in the arm's ranges whose sections meet and which is clear of the scene.
  std::mt19937_64 g(20261215);
  std::uniform_real_distribution<double> u(0, 1);
  Arm folded;
  for (int tries = 0;; ++tries) {
    ASSERT_LT(tries, 200000) << "no self-colliding configuration found";
    std::vector<double> v;
    for (const auto& sec : s.arm.sections) {
      v.push_back((2 * u(g) - 1) * *sec.curvature_max);
      v.push_back(*sec.length_min + (*sec.length_max - *sec.length_min) * u(g));
      v.push_back((2 * u(g) - 1) * M_PI);
    }
    folded = arm_of(s, {v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8]});
    if (self_collide(folded, CapModel::flat) && !collide(folded, CapModel::flat, object)) break;
  }
  PlanningChecks self;
  self.self_collision = true;
  for (const char* method : {"exact", "fcl-capsules:16"}) {
    for (const bool on : {false, true}) {
      auto ctx = make_planning_context(s, method, method == std::string("exact") ? "certified" : "ompl-discrete:0.01",
                                       CapModel::flat, on ? self : PlanningChecks{});
      auto si = ctx->setup->getSpaceInformation();
      ompl::base::State* st = si->allocState();
      arm_to_state(folded, st);
      EXPECT_EQ(si->isValid(st), !on) << method << (on ? " self on" : " self off");
      si->freeState(st);
    }
  }
  const PathCertificate with = certify_path({straight(s), folded}, CapModel::flat, object, self);
  EXPECT_FALSE(with.correct);
  EXPECT_EQ(with.first_colliding_edge, 0);
  const PathCertificate alone = certify_path({folded}, CapModel::flat, object, self);
  EXPECT_FALSE(alone.correct);
  EXPECT_TRUE(alone.self);
}

// Every planner solves an easy problem of the thin scene with exact + certified motions, and every
// path it returns is certified correct.
TEST(Planning, EveryPlannerReturnsCertifiedPaths) {
  const Scene s = scene("thin");
  for (const std::string& name : planner_names()) {
    auto ctx = make_planning_context(s, "exact", "certified", CapModel::flat);
    Arm goal = straight(s);
    goal.sections[2].phi = 1.0;
    goal.sections[2].kappa = 2.0;
    ASSERT_EQ(ctx->set_problem(straight(s), goal), PlanningContext::Endpoints::accepted);
    ctx->setup->setPlanner(make_planner(name, ctx->setup->getSpaceInformation()));
    // 2 s (one planner here uses its whole limit, the others stop at their first solution); once
    // more with 30 s where a slow (sanitizer) build found none: no timing threshold decides the test.
    ompl::base::PlannerStatus status = ctx->setup->solve(2.0);
    if (status != ompl::base::PlannerStatus::EXACT_SOLUTION) {
      ctx->setup->clear();
      status = ctx->setup->solve(30.0);
    }
    if (status != ompl::base::PlannerStatus::EXACT_SOLUTION) {
      ADD_FAILURE() << name << ": " << status.asString();
      continue;
    }
    EXPECT_TRUE(ctx->certify(ctx->setup->getSolutionPath()).correct) << name;
  }
}

// The stored problems (datasets/problems/) are valid planning queries: within the arm's ranges,
// exact clearance of at least 1 cm (the generator's rule, checked here independently), and the
// through-hole goals lie beyond the wall (tip x > 0.36) with their starts in front of it.
TEST(Problems, StoredStartsAndGoalsHaveClearance) {
  const std::string dir = std::string(CDECOM_DATASETS) + "/problems/";
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string file = entry.path().filename().string();
    const std::size_t dot = file.find('.');
    if (file.size() < 10 || file.substr(file.size() - 10) != ".start.csv") continue;
    const std::string scene_name = file.substr(0, dot), stem = dir + file.substr(0, file.size() - 10);
    const Scene s = scene(scene_name);
    const ExactObject object = prepare_object(s.object);
    auto space = make_arm_state_space(s.arm);
    for (const char* end : {".start.csv", ".goal.csv"}) {
      for (const ConfigurationRow& row : load_configuration_table(stem + end, s.arm, CapModel::flat)) {
        Arm q;
        q.sections = row.sections;
        require_in_bounds(q, *space, stem + end);
        EXPECT_GE(distance(q, CapModel::flat, object).distance, 0.01) << stem << end << " line " << row.line;
        const double tip_x = forward_kinematics(q).tip.back().translation().x();
        if (file.rfind("wall-hole.through-hole", 0) == 0) {
          if (std::string(end) == ".goal.csv") EXPECT_GT(tip_x, 0.36);
          else EXPECT_LT(tip_x, 0.20);
        }
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, 54);  // 27 problems
}
