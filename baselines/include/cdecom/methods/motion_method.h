#pragma once
// Motion checks behind one interface (motion-and-planning.md §1, §3): is the straight motion
// q(τ) = q0 + τ·(q1 − q0), τ ∈ [0, 1], in (κ, s, φ) per section (φ not wrapped) free of the object?
//   certified            the exact test of §3 (core/motion/certified_motion.h): never misses
//   discrete:R[:METHOD]  OMPL's discrete validator over any configuration method (make_method,
//                        default exact): states at most R·L apart, L the motion's length, endpoints
//                        included, stopping at the first colliding state (R ∈ (0, 1]).
// The metric: L = |Δq|_W with |Δq|_W² = Σ_i (ℓ²·Δκ_i)² + Δs_i² + (ℓ·Δφ_i)², ℓ = 1 m, i.e. plain
// Euclidean in (κ [1/m]·1 m², s [m], φ [rad]·1 m), like OMPL's RealVectorStateSpace. Because the
// motion is a straight line in (κ, s, φ), states R·L apart in any norm are the ⌈1/R⌉ + 1 equally
// spaced τ = k/⌈1/R⌉: the metric fixes what L is, not where the states fall.
#include <cstddef>
#include <memory>
#include <optional>
#include <string>

#include "cdecom/arm.h"
#include "cdecom/io/arm_description.h"
#include "cdecom/mesh/triangle_mesh.h"

namespace cdecom {

struct MotionVerdict {
  bool collision = false;
  std::optional<double> witness_tau;      // collision: a colliding τ (the first colliding state for discrete)
  std::optional<double> clearance_bound;  // certified only: a lower bound on the clearance along a free motion
  bool exhausted = false;                 // certified only: budget spent, reported as collision (conservative)
  std::size_t queries = 0;                // distance queries (certified) or states checked (discrete)
};

class MotionMethod {
 public:
  virtual ~MotionMethod() = default;
  virtual std::string name() const = 0;
  virtual void prepare(const TriangleMesh& object) = 0;  // world coordinates, once per object
  virtual void prepare_arm(const ArmDescription& /*arm*/) {}
  // Throws InputError for a bad motion (mismatched ends, invalid values, |κ|·w ≥ 1 with flat caps).
  virtual MotionVerdict check(const Arm& q0, const Arm& q1) = 0;
};

// "certified" or "discrete:R[:METHOD]" (METHOD any make_method name, colons included, e.g.
// "discrete:0.01:fcl-capsules:16"). Throws InputError for a bad name or R. self_collision: the
// verdict also counts self-collision between sections (core query/self_collision.h; certified:
// MotionCheckOptions::self_collision; discrete: the exact self query at every state). Without
// prepare() the object is empty (self-collision only).
std::unique_ptr<MotionMethod> make_motion_method(const std::string& spec, CapModel caps, bool self_collision = false);

// The number of states discrete:R checks on a motion: ⌈1/R⌉ + 1.
std::size_t discrete_states(double R);

// The motion's length in the metric above.
double motion_length(const Arm& q0, const Arm& q1);

}  // namespace cdecom
