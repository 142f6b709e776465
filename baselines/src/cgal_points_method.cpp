// cgal-points:N (see the header for the covering radii and what they guarantee).
#include "cgal_points_method.h"
#include "method_factories.h"

#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>

#include "cdecom/error.h"
#include "cdecom/kinematics/forward.h"

namespace cdecom {

namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Traits = CGAL::Search_traits_3<Kernel>;
using Search = CGAL::Orthogonal_k_neighbor_search<Traits>;
using Tree = Search::Tree;

const double kPi = std::acos(-1.0);

int ceil_count(double x) { return static_cast<int>(std::ceil(x - 1e-9)); }  // exact ratios stay put

// `count` points on the circle of radius rho about F's z axis, in the plane of F's x and y.
void add_ring(const Frame& F, const Vec3& centre, double rho, int count, std::vector<Vec3>& out) {
  for (int k = 0; k < count; ++k) {
    const double a = 2 * kPi * k / count;
    out.push_back(centre + rho * (std::cos(a) * F.linear().col(0) + std::sin(a) * F.linear().col(1)));
  }
}

// Flat end disc of radius w at E without its rim (the tube's end ring of m points is the rim).
// Covering: a point at radius ρ is within dρ/2 of a ring ρ_j and within π/M_j in angle of one of
// its M_j samples; the chord is |p−q|² = (ρ−ρ_j)² + 4ρρ_j sin²(Δα/2), with ρ ≤ ρ_j + dρ/2.
double add_disc(const Frame& E, double w, double h, int m, std::vector<Vec3>& out) {
  const int K = std::max(1, ceil_count(w / h));
  const double dr = w / K;
  const auto chord2 = [dr](double rho, int count) {
    const double s = std::sin(kPi / (2 * count));
    return dr * dr / 4 + 4 * rho * (rho + dr / 2) * s * s;
  };
  double r2 = chord2(w, m);
  out.push_back(E.translation());  // ρ_0 = 0: chord dρ/2
  for (int k = 1; k < K; ++k) {
    const double rho = k * dr;
    const int count = std::max(3, ceil_count(2 * kPi * rho / h));
    add_ring(E, E.translation(), rho, count, out);
    r2 = std::max(r2, chord2(rho, count));
  }
  return std::sqrt(std::max(r2, dr * dr / 4));
}

// Hemisphere of radius w at E bulging along sign·z, without its equator (the tube's end ring).
// Covering: a point at latitude λ is within dλ/2 of a ring λ_j and within π/M_j in longitude of
// a sample; on the sphere |p−q|² = 4w² sin²(Δλ/2) + 4w² cos λ cos λ_j sin²(Δα/2), with
// cos λ ≤ cos(max(0, λ_j − dλ/2)).
double add_hemisphere(const Frame& E, double w, double h, int m, double sign, std::vector<Vec3>& out) {
  const int K = std::max(1, ceil_count(0.5 * kPi * w / h));
  const double dlat = 0.5 * kPi / K;
  const auto chord2 = [w, dlat](double lat, int count) {
    const double a = std::sin(dlat / 4), b = std::sin(kPi / (2 * count));
    return 4 * w * w * (a * a + std::cos(std::max(0.0, lat - dlat / 2)) * std::cos(lat) * b * b);
  };
  double r2 = chord2(0, m);
  const Vec3 z = E.linear().col(2);
  for (int k = 1; k < K; ++k) {
    const double lat = k * dlat, rho = w * std::cos(lat);
    const int count = std::max(3, ceil_count(2 * kPi * rho / h));
    add_ring(E, E.translation() + sign * w * std::sin(lat) * z, rho, count, out);
    r2 = std::max(r2, chord2(lat, count));
  }
  out.push_back(E.translation() + sign * w * z);  // the pole: cos λ_K = 0
  return std::sqrt(std::max(r2, chord2(0.5 * kPi, 1)));
}

}  // namespace

double sample_arm_surface(const Arm& arm, CapModel caps, int n, std::vector<Vec3>& out) {
  validate_arm(arm, caps);
  const ArmFrames frames = forward_kinematics(arm);
  double radius = 0;
  for (std::size_t i = 0; i < arm.sections.size(); ++i) {
    const Section& sec = arm.sections[i];
    const double w = sec.w;
    // Spacing h so that the section's closed surface (tube + caps) gets about n points.
    const double area = 2 * kPi * w * sec.s + (caps == CapModel::flat ? 2 : 4) * kPi * w * w;
    const double h = std::sqrt(area / n);
    const int m = std::max(3, ceil_count(2 * kPi * w / h));
    const int rings = std::max(1, ceil_count(sec.s / h));
    const double ds = sec.s / rings;
    const Frame& F = frames.start[i];
    for (int j = 0; j <= rings; ++j) {
      const Frame G = F * arc_transform(sec.kappa, ds * j);
      add_ring(G, G.translation(), w, m, out);
    }
    // Tube: a point is within ds/2 along and π/m around of a sample. The surface's tangents along
    // (length ≤ 1 + |κ|w per unit σ) and around (w per radian) are orthogonal, so the straight
    // parameter path gives a chord ≤ √(((1+|κ|w)·ds/2)² + (πw/m)²).
    double r = std::hypot((1 + std::abs(sec.kappa) * w) * ds / 2, kPi * w / m);
    const Frame& E = frames.tip[i];
    if (caps == CapModel::flat) {
      r = std::max(r, add_disc(F, w, h, m, out));
      r = std::max(r, add_disc(E, w, h, m, out));
    } else {
      r = std::max(r, add_hemisphere(F, w, h, m, -1.0, out));
      r = std::max(r, add_hemisphere(E, w, h, m, 1.0, out));
    }
    radius = std::max(radius, r);
  }
  return radius;
}

double sample_mesh_surface(const TriangleMesh& mesh, double h, std::vector<Vec3>& out) {
  const std::ptrdiff_t first = static_cast<std::ptrdiff_t>(out.size());
  double radius = 0;
  for (const auto& t : mesh.triangles) {
    const Vec3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    const double longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int k = std::max(1, ceil_count(longest / h));
    // Weights as integer ratios, so a vertex or an edge point shared with a neighbour of the same
    // k comes out bit for bit the same and is stored once (deduplicated below).
    for (int i = 0; i <= k; ++i)
      for (int j = 0; i + j <= k; ++j)
        out.push_back(double(k - i - j) / k * a + double(i) / k * b + double(j) / k * c);
    // Each of the k² sub-triangles is similar to t; a triangle lies within (longest edge)/√3 of
    // its vertices (the circumradius when acute, less otherwise).
    radius = std::max(radius, longest / k / std::sqrt(3.0));
  }
  const auto less = [](const Vec3& p, const Vec3& q) {
    return std::lexicographical_compare(p.data(), p.data() + 3, q.data(), q.data() + 3);
  };
  std::sort(out.begin() + first, out.end(), less);
  out.erase(std::unique(out.begin() + first, out.end()), out.end());
  return radius;
}

struct CgalPointsMethod::Cloud {
  Tree tree;
  std::size_t node_bytes = 0;

  explicit Cloud(const std::vector<Vec3>& points) {
    for (const Vec3& p : points) tree.insert(Point(p.x(), p.y(), p.z()));
    tree.build();  // now, so the first query does not pay for it
    count(tree.root());
  }
  void count(Tree::Node_const_handle node) {
    if (node->is_leaf()) {
      node_bytes += sizeof(Tree::Leaf_node);
      return;
    }
    const auto inner = static_cast<Tree::Internal_node_const_handle>(node);
    node_bytes += sizeof(Tree::Internal_node);
    count(inner->lower());
    count(inner->upper());
  }
};

CgalPointsMethod::CgalPointsMethod(int n, CapModel caps) : n_(n), caps_(caps) {}

CgalPointsMethod::~CgalPointsMethod() = default;

std::string CgalPointsMethod::name() const { return "cgal-points:" + std::to_string(n_); }

void CgalPointsMethod::prepare(const TriangleMesh& object) {
  double area = 0;
  for (const auto& t : object.triangles)
    area += 0.5 * (object.vertices[t[1]] - object.vertices[t[0]]).cross(object.vertices[t[2]] - object.vertices[t[0]]).norm();
  if (object.triangles.empty() || !(area > 0)) throw InputError(name() + ": the object mesh has no area to sample");
  // About N points over the object, as over each arm section.
  std::vector<Vec3> points;
  object_radius_ = sample_mesh_surface(object, std::sqrt(area / n_), points);
  object_ = std::make_unique<Cloud>(points);
}

void CgalPointsMethod::set_configuration(const Arm& arm) {
  arm_points_.clear();
  arm_radius_ = sample_arm_surface(arm, caps_, n_, arm_points_);
}

double CgalPointsMethod::closest(double stop) const {
  if (!object_ || arm_points_.empty())
    throw std::logic_error(name() + ": prepare and set_configuration come before a query");
  double best = std::numeric_limits<double>::infinity();
  for (const Vec3& p : arm_points_) {
    Search search(object_->tree, Point(p.x(), p.y(), p.z()), 1);
    best = std::min(best, search.begin()->second);  // squared distance
    if (best <= stop * stop && stop >= 0) break;
  }
  return std::sqrt(best);
}

bool CgalPointsMethod::collide() { return closest(arm_radius_ + object_radius_) <= arm_radius_ + object_radius_; }

std::optional<double> CgalPointsMethod::distance() {
  const double d = closest(arm_radius_ + object_radius_);
  return d <= arm_radius_ + object_radius_ ? 0.0 : d;
}

double CgalPointsMethod::closest_pair_distance() const { return closest(-1); }

std::size_t CgalPointsMethod::object_point_count() const { return object_ ? object_->tree.size() : 0; }

std::size_t CgalPointsMethod::model_bytes() const { return arm_points_.size() * sizeof(Vec3); }

// The tree keeps a copy of the points, a pointer to each, and its nodes.
std::size_t CgalPointsMethod::object_bytes() const {
  return object_ ? object_->tree.size() * (sizeof(Point) + sizeof(const Point*)) + object_->node_bytes : 0;
}

std::unique_ptr<Method> make_cgal_points_method(const std::string& name, int n, bool has_resolution, CapModel caps) {
  if (name != "cgal-points") return nullptr;
  require_resolution(name, n, has_resolution, 24, "points", 2000);
  return std::make_unique<CgalPointsMethod>(n, caps);
}

}  // namespace cdecom
