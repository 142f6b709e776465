// cgal-points:N (see the header for the covering radii, the object's spacing rule and what they
// guarantee).
#include "cgal_points_method.h"
#include "method_factories.h"

#include <CGAL/Kd_tree.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "cdecom/error.h"
#include "cdecom/kinematics/forward.h"

namespace cdecom {

namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using Point = Kernel::Point_3;
using Traits = CGAL::Search_traits_3<Kernel>;
// Sliding-midpoint splits, buckets of 10, extended nodes: each internal node stores its children's
// tight extents along the cut, which the dual-tree search uses as boxes.
using Tree = CGAL::Kd_tree<Traits>;

const double kPi = std::acos(-1.0);

int ceil_count(double x) { return static_cast<int>(std::ceil(x - 1e-9)); }  // exact ratios stay put

// Sub-divisions of a triangle's edges at lattice spacing h, so that longest/k ≤ h (no tolerance:
// the covering radius must stay ≤ h/√3); a double, so that counting cannot overflow.
double lattice_divisions(double longest, double h) { return std::max(1.0, std::ceil(longest / h)); }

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

double arm_sample_spacing(double w, double s, CapModel caps, int n) {
  const double area = 2 * kPi * w * s + (caps == CapModel::flat ? 2 : 4) * kPi * w * w;
  return std::sqrt(area / n);
}

// sample_arm_surface below takes m = max(3, ⌈2πw/h⌉) ≤ max(3, 2πw/h + 1) points around and
// rings = max(1, ⌈s/h⌉) ≤ s/h + 1 intervals along, so Δσ = s/rings ≥ hs/(s + h); its tube term
// √(((1+|κ|w)Δσ/2)² + (πw/m)²) is then at least ρ (the factor 1 + |κ|w ≥ 1 dropped), whatever κ,
// and the section's radius max(r_tube, r_cap) too. h = √(A(s)/N) grows with s, hs/(s + h) grows
// with h and s, πw/max(3, 2πw/h + 1) with h: ρ grows with s, so ρ(w, s_min) bounds every s ≥ s_min.
double arm_radius_lower_bound(double w, double s, CapModel caps, int n) {
  const double h = arm_sample_spacing(w, s, caps, n);
  const double along = s > 0 ? h * s / (2 * (s + h)) : 0.0;
  const double around = kPi * w / std::max(3.0, 2 * kPi * w / h + 1);
  return std::hypot(along, around);
}

double sample_arm_surface(const Arm& arm, CapModel caps, int n, std::vector<Vec3>& out) {
  validate_arm(arm, caps);
  const ArmFrames frames = forward_kinematics(arm);
  double radius = 0;
  for (std::size_t i = 0; i < arm.sections.size(); ++i) {
    const Section& sec = arm.sections[i];
    const double w = sec.w;
    // Spacing h so that the section's closed surface (tube + caps) gets about n points.
    const double h = arm_sample_spacing(w, sec.s, caps, n);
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
    const int k = static_cast<int>(lattice_divisions(longest, h));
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


std::size_t mesh_sample_count_bound(const TriangleMesh& mesh, double h) {
  double count = 0;
  for (const auto& t : mesh.triangles) {
    const Vec3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    const double k = lattice_divisions(std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()}), h);
    count += (k + 1) * (k + 2) / 2;
  }
  const double most = static_cast<double>(std::numeric_limits<std::size_t>::max());
  return count >= most ? std::numeric_limits<std::size_t>::max() : static_cast<std::size_t>(count);
}

namespace {

// An axis-aligned box holding a Kd-tree node's points.
struct Box {
  double lo[3], hi[3];
};

// Squared distance between two boxes, summed in the same order as point_distance2, so that for
// points inside the boxes box_distance2 ≤ point_distance2 holds in floating point too (every step
// is a monotone rounding of a larger-or-equal exact value): the pruning never drops a pair it
// should have looked at.
double box_distance2(const Box& a, const Box& b) {
  double d2 = 0;
  for (int i = 0; i < 3; ++i) {
    const double g = std::max({a.lo[i] - b.hi[i], b.lo[i] - a.hi[i], 0.0});
    d2 += g * g;
  }
  return d2;
}

double point_distance2(const Point& p, const Point& q) {
  const double dx = p.x() - q.x(), dy = p.y() - q.y(), dz = p.z() - q.z();
  return dx * dx + dy * dy + dz * dz;
}

double box_size2(const Box& b) {
  double d2 = 0;
  for (int i = 0; i < 3; ++i) d2 += (b.hi[i] - b.lo[i]) * (b.hi[i] - b.lo[i]);
  return d2;
}

// The boxes of an internal node's two children: the parent's box with the cut coordinate
// replaced by each child's tight extent (which the extended node stores).
void child_boxes(const Tree::Internal_node* node, const Box& parent, Box& lower, Box& upper) {
  const int d = node->cutting_dimension();
  lower = upper = parent;
  lower.lo[d] = node->lower_low_value();
  lower.hi[d] = node->lower_high_value();
  upper.lo[d] = node->upper_low_value();
  upper.hi[d] = node->upper_high_value();
}

// Dual-tree branch and bound for the closest pair between the arm tree (a) and the object tree
// (o): a pair of nodes is opened only while its boxes are closer than the best pair so far, the
// larger box is split first, and the closer child pair is visited first, so `best2` falls fast
// and most of both trees is never entered. Stops at the first pair ≤ stop2.
struct PairSearch {
  double best2, stop2;
  bool done = false;

  void leaves(const Tree::Leaf_node* a, const Tree::Leaf_node* o) {
    for (auto p = a->begin(); p != a->end(); ++p)
      for (auto q = o->begin(); q != o->end(); ++q) {
        const double d2 = point_distance2(*p, *q);
        if (d2 < best2) {
          best2 = d2;
          if (best2 <= stop2) {
            done = true;
            return;
          }
        }
      }
  }

  void visit(Tree::Node_const_handle a, const Box& ba, Tree::Node_const_handle o, const Box& bo) {
    if (a->is_leaf() && o->is_leaf()) {
      leaves(static_cast<const Tree::Leaf_node*>(a), static_cast<const Tree::Leaf_node*>(o));
      return;
    }
    const bool split_arm = o->is_leaf() || (!a->is_leaf() && box_size2(ba) >= box_size2(bo));
    Box first, second;
    Tree::Node_const_handle n1, n2;
    double g1, g2;
    if (split_arm) {
      const auto* in = static_cast<const Tree::Internal_node*>(a);
      child_boxes(in, ba, first, second);
      n1 = in->lower(), n2 = in->upper();
      g1 = box_distance2(first, bo), g2 = box_distance2(second, bo);
    } else {
      const auto* in = static_cast<const Tree::Internal_node*>(o);
      child_boxes(in, bo, first, second);
      n1 = in->lower(), n2 = in->upper();
      g1 = box_distance2(ba, first), g2 = box_distance2(ba, second);
    }
    if (g2 < g1) {
      std::swap(first, second);
      std::swap(n1, n2);
      std::swap(g1, g2);
    }
    if (g1 < best2) {
      split_arm ? visit(n1, first, o, bo) : visit(a, ba, n1, first);
      if (done) return;
    }
    if (g2 < best2) split_arm ? visit(n2, second, o, bo) : visit(a, ba, n2, second);
  }
};

std::size_t node_bytes(Tree::Node_const_handle node) {
  if (node->is_leaf()) return sizeof(Tree::Leaf_node);
  const auto* in = static_cast<const Tree::Internal_node*>(node);
  return sizeof(Tree::Internal_node) + node_bytes(in->lower()) + node_bytes(in->upper());
}

// ρ_ref of a description: the smallest lower bound over its sections, each at its length_min
// (0 when not given).
double reference_radius(const ArmDescription& arm, CapModel caps, int n, const std::string& who) {
  if (arm.sections.empty()) throw InputError(who + ": the arm description has no sections");
  double rho = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < arm.sections.size(); ++i) {
    const SectionShape& s = arm.sections[i];
    if (!(s.radius > 0) || !std::isfinite(s.radius))
      throw InputError(who + ": sections[" + std::to_string(i) + "].radius must be positive and finite");
    const double length = s.length_min && std::isfinite(*s.length_min) ? std::max(0.0, *s.length_min) : 0.0;
    rho = std::min(rho, arm_radius_lower_bound(s.radius, length, caps, n));
  }
  return rho;
}

// The nominal arm when prepare_arm is never called: datasets/arms/octarm.json's radii and
// shortest lengths.
ArmDescription nominal_arm() {
  ArmDescription a;
  a.name = "nominal octarm";
  for (const auto& [w, s] : {std::pair{0.045, 0.25}, std::pair{0.035, 0.20}, std::pair{0.025, 0.15}}) {
    SectionShape shape;
    shape.radius = w;
    shape.length_min = s;
    a.sections.push_back(shape);
  }
  return a;
}

}  // namespace

struct CgalPointsMethod::Cloud {
  Tree tree;
  Box box{};

  explicit Cloud(const std::vector<Vec3>& points) { assign(points); }
  // Builds now, so that no query pays for it.
  void assign(const std::vector<Vec3>& points) {
    tree.clear();
    tree.reserve(points.size());
    for (const Vec3& p : points) tree.insert(Point(p.x(), p.y(), p.z()));
    tree.build();
    const auto& r = tree.bounding_box();  // tight: from the points
    for (int i = 0; i < 3; ++i) box.lo[i] = r.min_coord(i), box.hi[i] = r.max_coord(i);
  }
  // The tree keeps a copy of the points, the pointer array it was built with (cleared, not
  // released) and its nodes.
  std::size_t bytes() const {
    return tree.size() * (sizeof(Point) + sizeof(const Point*)) + (tree.size() ? node_bytes(tree.root()) : 0);
  }
};

CgalPointsMethod::CgalPointsMethod(int n, CapModel caps, std::size_t max_object_points)
    : n_(n), caps_(caps), max_object_points_(max_object_points) {
  reference_radius_ = reference_radius(nominal_arm(), caps_, n_, name());
}

CgalPointsMethod::~CgalPointsMethod() = default;

std::string CgalPointsMethod::name() const { return "cgal-points:" + std::to_string(n_); }

double CgalPointsMethod::object_spacing_target() const {
  return std::sqrt(3.0) * kObjectRadiusFraction * reference_radius_;
}

void CgalPointsMethod::prepare(const TriangleMesh& object) {
  double area = 0;
  for (const auto& t : object.triangles)
    area += 0.5 * (object.vertices[t[1]] - object.vertices[t[0]]).cross(object.vertices[t[2]] - object.vertices[t[0]]).norm();
  if (object.triangles.empty() || !(area > 0)) throw InputError(name() + ": the object mesh has no area to sample");
  mesh_ = object;
  sample_object();
}

void CgalPointsMethod::prepare_arm(const ArmDescription& arm) {
  const double rho = reference_radius(arm, caps_, n_, name());
  if (rho == reference_radius_) return;
  reference_radius_ = rho;
  if (object_) sample_object();  // prepare came first: resample here, not in a query
}

// The rule's spacing, or under the cap the smallest spacing whose lattice fits: the count falls
// as h grows and is 3 per triangle (vertices only) once h reaches the longest edge.
void CgalPointsMethod::sample_object() {
  double h = object_spacing_target();
  capped_ = mesh_sample_count_bound(mesh_, h) > max_object_points_;
  if (capped_) {
    double hi = 0;
    for (const auto& t : mesh_.triangles) {
      const Vec3 &a = mesh_.vertices[t[0]], &b = mesh_.vertices[t[1]], &c = mesh_.vertices[t[2]];
      hi = std::max({hi, (b - a).norm(), (c - b).norm(), (a - c).norm()});
    }
    double lo = h;  // over the cap
    if (mesh_sample_count_bound(mesh_, hi) <= max_object_points_) {
      for (int it = 0; it < 200 && hi - lo > 1e-12 * hi; ++it) {
        const double mid = 0.5 * (lo + hi);
        (mesh_sample_count_bound(mesh_, mid) <= max_object_points_ ? hi : lo) = mid;
      }
    }
    h = std::max(h, hi);  // at the longest edge at the least: every vertex is kept
  }
  std::vector<Vec3> points;
  object_radius_ = sample_mesh_surface(mesh_, h, points);
  object_spacing_ = h;
  object_ = std::make_unique<Cloud>(points);
}

void CgalPointsMethod::set_configuration(const Arm& arm) {
  arm_points_.clear();
  arm_radius_ = sample_arm_surface(arm, caps_, n_, arm_points_);
  if (arm_)
    arm_->assign(arm_points_);
  else
    arm_ = std::make_unique<Cloud>(arm_points_);
}

double CgalPointsMethod::closest(double stop, double limit) const {
  if (!object_ || !arm_ || arm_points_.empty())
    throw std::logic_error(name() + ": prepare and set_configuration come before a query");
  const double inf = std::numeric_limits<double>::infinity();
  // Pairs with d² > limit² are never looked at: start `best` just above limit².
  PairSearch search{limit < inf ? std::nextafter(limit * limit, inf) : inf, stop >= 0 ? stop * stop : -1.0};
  if (box_distance2(arm_->box, object_->box) < search.best2)
    search.visit(arm_->tree.root(), arm_->box, object_->tree.root(), object_->box);
  return limit < inf && search.best2 > limit * limit ? inf : search.best2;  // squared
}

// Compared squared on both sides, so that collide() and distance() == 0 agree to the last bit.
bool CgalPointsMethod::collide() {
  const double r = arm_radius_ + object_radius_;
  return closest(r, r) <= r * r;
}

std::optional<double> CgalPointsMethod::distance() {
  const double r = arm_radius_ + object_radius_;
  if (closest(r, r) <= r * r) return 0.0;  // the cheap search first: pairs within r only
  return std::sqrt(closest(-1, std::numeric_limits<double>::infinity()));
}

double CgalPointsMethod::closest_pair_distance() const {
  return std::sqrt(closest(-1, std::numeric_limits<double>::infinity()));
}

std::vector<Vec3> CgalPointsMethod::object_points() const {
  std::vector<Vec3> out;
  if (object_)
    for (const Point& p : object_->tree) out.emplace_back(p.x(), p.y(), p.z());
  return out;
}

std::size_t CgalPointsMethod::object_point_count() const { return object_ ? object_->tree.size() : 0; }

std::size_t CgalPointsMethod::model_bytes() const {
  return arm_points_.size() * sizeof(Vec3) + (arm_ ? arm_->bytes() : 0);
}

// The object's tree and the mesh kept for resampling in prepare_arm.
std::size_t CgalPointsMethod::object_bytes() const { return object_ ? object_->bytes() + mesh_.bytes() : 0; }

std::unique_ptr<Method> make_cgal_points_method(const MethodSpec& spec, CapModel caps) {
  if (spec.family != "cgal-points") return nullptr;
  require_resolution(spec, 24, "points", 2000);
  choose_options(spec, {});
  return std::make_unique<CgalPointsMethod>(spec.resolution, caps);
}

}  // namespace cdecom
