#pragma once
// cgal-points:N — the point-cloud alternative done as a CGAL user would: the object's surface
// sampled densely ONCE (prepare / prepare_arm) into a CGAL Kd-tree; per configuration the exact
// arm surface sampled with about N points per section into a second Kd-tree; the queries are one
// dual-tree branch and bound over the two trees (node pairs pruned by the distance between their
// boxes, closer pairs first), which
//   collide:  looks only for a pair within R = r_a + r_o and stops at the first one;
//   distance: the same search first (a pair within R: the answer is 0); else the closest pair,
//             pruning against the best pair found so far.
//
// Covering radii (every surface point lies within r of a sample; derived in the .cpp):
//   arm:    per section max(r_tube, r_cap), r_tube = √(((1+|κ|w)·Δσ/2)² + (πw/m)²) for m points
//           around and ring spacing Δσ along the backbone at spacing h_a = √(A/N), A = the section's
//           closed area (2πws + 2πw² flat, + 4πw² round); caps on concentric rings, by their chords;
//   object: a barycentric lattice of k² sub-triangles per triangle, r_o = (longest sub-edge)/√3
//           ≤ h_o/√3 at lattice spacing h_o.
//
// The object's spacing rule (r_o is a stated fraction of the arm's radius at the same N):
//   Whatever κ, a section of radius w and length s ≥ s_min is covered no better than
//     r_a,i ≥ ρ(w, s_min) = √((h s/(2(s+h)))² + (πw/max(3, 2πw/h + 1))²),  h = h_a(w, s_min),
//   (ρ is the tube term with the ceilings replaced by x + 1, and grows with s). With
//   ρ_ref = min over the arm's sections of ρ(w_i, s_min,i) (the thinnest-sampled section; s_min =
//   length_min, or 0 when the description gives none, the infimum over all lengths), the object is
//   sampled at h_o = √3 · f · ρ_ref with f = 1/4, so that
//     r_o ≤ h_o/√3 = f·ρ_ref ≤ r_a,i / 4  for every section i of every configuration of the arm
//   (κ, φ free, s ≥ length_min), hence r_o ≤ r_a/4.
//   Which arm: the one given to prepare_arm (before or after prepare: after, the object is
//   resampled there, never in a query). Without prepare_arm, a nominal arm: the project's OctArm
//   (datasets/arms/octarm.json: radii 45/35/25 mm, length_min 0.25/0.20/0.15 m), which makes the
//   reference section w = 25 mm, s_min = 0.15 m (metres assumed; call prepare_arm for other arms).
//   Cap: at most max_object_points (default 2,000,000) lattice points, counted before shared
//   points are merged (mesh_sample_count_bound). If the rule's spacing would exceed it, the
//   smallest spacing under the cap is used (bisection on the count, to 1e-12 relative) and
//   object_spacing_capped() says so; r_o is then larger than f·ρ_ref (object_radius() is always
//   the true covering radius). A mesh of more than cap/3 triangles keeps its vertices only.
//
// Guarantees (always, with the r_a and r_o actually used, whether or not the rule or the cap hold):
// if the surfaces touch at p, samples a, o exist with |a−p| ≤ r_a and |o−p| ≤ r_o, so the closest
// pair is ≤ r_a + r_o: collision is reported then (no missed surface contact; false alarms only
// where the true separation is ≤ r_a + r_o). Samples lie on the surfaces, so the closest-pair
// distance d_s bounds the true separation d: d ≤ d_s ≤ d + r_a + r_o, with r_a + r_o ≤ 1.25·r_a
// under the rule. Surfaces only: an arm wholly inside a closed object is missed.
#include <cstddef>
#include <memory>
#include <vector>

#include "cdecom/methods/method.h"

namespace cdecom {

struct MethodSpec;  // method_factories.h

class CgalPointsMethod final : public Method {
 public:
  static constexpr double kObjectRadiusFraction = 0.25;          // f: r_o ≤ f · r_a,i
  static constexpr std::size_t kDefaultMaxObjectPoints = 2000000;  // the cap on the object's cloud

  CgalPointsMethod(int points_per_section, CapModel caps, std::size_t max_object_points = kDefaultMaxObjectPoints);
  ~CgalPointsMethod() override;
  std::string name() const override;
  // Samples the object at the rule's spacing for the current arm (nominal until prepare_arm) and
  // builds its Kd-tree.
  void prepare(const TriangleMesh& object) override;
  // Fixes the reference section from the description; resamples a prepared object if the
  // spacing changes. Throws InputError for no sections or a radius that is not positive.
  void prepare_arm(const ArmDescription& arm) override;
  // Samples the arm and builds its Kd-tree.
  void set_configuration(const Arm& arm) override;
  // Some pair ≤ arm_radius() + object_radius().
  bool collide() override;
  // The closest-pair distance, or 0 where collide() reports a collision (the interface's rule).
  std::optional<double> distance() override;
  std::size_t model_bytes() const override;
  std::size_t object_bytes() const override;

  // For tests and tables: the clouds, their covering radii and the spacing rule.
  const std::vector<Vec3>& arm_points() const { return arm_points_; }
  std::vector<Vec3> object_points() const;  // a copy of the tree's points
  std::size_t object_point_count() const;
  double arm_radius() const { return arm_radius_; }
  double object_radius() const { return object_radius_; }
  double reference_arm_radius() const { return reference_radius_; }  // ρ_ref
  double object_spacing_target() const;      // √3 · f · ρ_ref, what the rule asks for
  double object_spacing() const { return object_spacing_; }  // what was used (≥ the target)
  bool object_spacing_capped() const { return capped_; }     // the cap made it coarser
  double closest_pair_distance() const;  // unclamped

 private:
  struct Cloud;
  // Smallest arm–object sample distance by the dual-tree search. Stops at the first pair ≤ stop
  // (stop < 0: never); does not look for pairs farther than `limit` (+inf when none is ≤ limit).
  double closest(double stop, double limit) const;
  void sample_object();
  int n_;
  CapModel caps_;
  std::size_t max_object_points_;
  TriangleMesh mesh_;  // kept to resample when prepare_arm comes after prepare
  std::unique_ptr<Cloud> object_, arm_;
  std::vector<Vec3> arm_points_;
  double arm_radius_ = 0, object_radius_ = 0, reference_radius_ = 0, object_spacing_ = 0;
  bool capped_ = false;
};

// The arm's sample spacing for a section: h_a = √(A/N), A its closed surface area (tube + caps).
double arm_sample_spacing(double w, double s, CapModel caps, int points_per_section);

// ρ(w, s): a lower bound on the covering radius sample_arm_surface gives any section of radius w
// and length ≥ s, whatever its curvature (s = 0: over all lengths).
double arm_radius_lower_bound(double w, double s, CapModel caps, int points_per_section);

// Samples the arm surface with about `points_per_section` points per section (each section a
// closed surface: tube plus its two end discs or hemispheres); returns the covering radius.
double sample_arm_surface(const Arm& arm, CapModel caps, int points_per_section, std::vector<Vec3>& out);

// Lattice-samples every triangle at spacing ≤ h (deterministic; shared points once); returns the
// covering radius.
double sample_mesh_surface(const TriangleMesh& mesh, double h, std::vector<Vec3>& out);

// How many points sample_mesh_surface(mesh, h) generates before merging shared ones (≥ what it
// keeps): Σ (k+1)(k+2)/2 over the triangles.
std::size_t mesh_sample_count_bound(const TriangleMesh& mesh, double h);

// The family's factory (MethodFactory): "cgal-points" with N >= 24, else nullptr.
std::unique_ptr<Method> make_cgal_points_method(const MethodSpec& spec, CapModel caps);

}  // namespace cdecom
