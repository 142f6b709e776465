#pragma once
// cgal-points:N — the point-cloud alternative: the exact arm surface sampled with about N points
// per section for every configuration, the object's surface sampled once at spacing √(area/N)
// (N points' worth; the per-triangle lattice stores more on meshes with slivers), and the closest
// pair found through a CGAL Kd-tree over the object's cloud, one arm sample at a time.
//
// Covering radii (every surface point lies within r of a sample; derived in the .cpp):
//   arm:    per section max(r_tube, r_cap), r_tube = √(((1+|κ|w)·Δσ/2)² + (πw/m)²) for m points
//           around and ring spacing Δσ along the backbone; caps on concentric rings, by their chords;
//   object: a barycentric lattice of k² sub-triangles per triangle, r = (longest sub-edge)/√3.
// If the surfaces touch at p, samples a, o exist with |a−p| ≤ r_a and |o−p| ≤ r_o, so the closest
// pair is ≤ r_a + r_o: collision is reported then (no missed surface contact, some false alarms).
// Samples lie on the surfaces, so the closest-pair distance d_s bounds the true separation d:
// d ≤ d_s ≤ d + r_a + r_o. Surfaces only: an arm wholly inside a closed object is missed.
#include <memory>
#include <vector>

#include "cdecom/methods/method.h"

namespace cdecom {

class CgalPointsMethod final : public Method {
 public:
  CgalPointsMethod(int points_per_section, CapModel caps);
  ~CgalPointsMethod() override;
  std::string name() const override;
  void prepare(const TriangleMesh& object) override;
  void set_configuration(const Arm& arm) override;
  // Closest pair ≤ arm_radius() + object_radius().
  bool collide() override;
  // The closest-pair distance, or 0 where collide() reports a collision (the interface's rule).
  std::optional<double> distance() override;
  std::size_t model_bytes() const override;
  std::size_t object_bytes() const override;

  // For tests and tables: the clouds and their covering radii.
  const std::vector<Vec3>& arm_points() const { return arm_points_; }
  std::size_t object_point_count() const;
  double arm_radius() const { return arm_radius_; }
  double object_radius() const { return object_radius_; }
  double closest_pair_distance() const;  // unclamped

 private:
  struct Cloud;
  // Smallest distance from an arm sample to the object cloud, stopping once it is ≤ stop.
  double closest(double stop) const;
  int n_;
  CapModel caps_;
  std::unique_ptr<Cloud> object_;
  std::vector<Vec3> arm_points_;
  double arm_radius_ = 0, object_radius_ = 0;
};

// Samples the arm surface with about `points_per_section` points per section (each section a
// closed surface: tube plus its two end discs or hemispheres); returns the covering radius.
double sample_arm_surface(const Arm& arm, CapModel caps, int points_per_section, std::vector<Vec3>& out);

// Lattice-samples every triangle at spacing ≤ h (deterministic; shared points once); returns the
// covering radius.
double sample_mesh_surface(const TriangleMesh& mesh, double h, std::vector<Vec3>& out);

// The family's factory (MethodFactory): "cgal-points" with N >= 24, else nullptr.
std::unique_ptr<Method> make_cgal_points_method(const std::string& name, int n, bool has_resolution, CapModel caps);

}  // namespace cdecom
