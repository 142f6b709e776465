// The CGAL oracle of design note §5. This is the only CGAL translation unit of the library: the
// AABB trees, the wedge clip (written here on purpose, independently of core's clip/, so the
// oracle checks it), and the certified best-first bisection over backbone pieces and disc cells.
#include "cdecom/groundtruth/oracle.h"

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/intersections.h>
#include <CGAL/squared_distance_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <queue>
#include <stdexcept>
#include <vector>

#include "cdecom/kinematics/forward.h"
#include "cdecom/kinematics/stable_functions.h"

namespace cdecom {

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::collide: return "collide";
    case Verdict::free: return "free";
    case Verdict::unresolved: return "unresolved";
  }
  return "?";
}

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Triangle = K::Triangle_3;
using Segment = K::Segment_3;
using TriTree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_triangle_primitive<K, std::vector<Triangle>::const_iterator>>>;
using SegTree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_segment_primitive<K, std::vector<Segment>::const_iterator>>>;
using SurfaceMesh = CGAL::Surface_mesh<Point>;

constexpr double kInf = std::numeric_limits<double>::infinity();

Point P(const Vec3& v) { return Point(v.x(), v.y(), v.z()); }
Vec3 V(const Point& p) { return Vec3(p.x(), p.y(), p.z()); }

// A point set made of triangles, queried for point distance. Slivers (sin of the smallest angle
// below 1e-6) are replaced by their edges, because CGAL's plane projection loses accuracy on them;
// their largest height is kept as `slack`: dist(p, edges) − slack ≤ dist(p, sliver) ≤ dist(p, edges).
class PointSet {
 public:
  void add_triangle(const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 n = (b - a).cross(c - a);
    const double la = (b - a).norm(), lb = (c - b).norm(), lc = (a - c).norm();
    const double lmax = std::max({la, lb, lc});
    if (lmax == 0) return add_point(a);
    const double prod = std::max({la * lc, la * lb, lb * lc});  // the two longest edges' product
    if (n.norm() > 1e-6 * prod) {
      tris_.emplace_back(P(a), P(b), P(c));
      return;
    }
    slack_ = std::max(slack_, n.norm() / lmax);
    add_segment(a, b);
    add_segment(b, c);
    add_segment(c, a);
  }
  void add_segment(const Vec3& a, const Vec3& b) {
    if (a == b) return add_point(a);
    segs_.emplace_back(P(a), P(b));
  }
  void add_point(const Vec3& a) { points_.push_back(a); }

  // Builds the trees and the distance search structures eagerly, so later const queries are
  // thread-safe.
  void build() {
    if (!tris_.empty()) {
      ttree_.rebuild(tris_.begin(), tris_.end());
      ttree_.accelerate_distance_queries();
      (void)ttree_.squared_distance(tris_.front().vertex(0));
    }
    if (!segs_.empty()) {
      stree_.rebuild(segs_.begin(), segs_.end());
      stree_.accelerate_distance_queries();
      (void)stree_.squared_distance(segs_.front().source());
    }
  }
  bool empty() const { return tris_.empty() && segs_.empty() && points_.empty(); }
  double slack() const { return slack_; }

  // Distance from p to the triangles, sliver edges and points kept (+inf when empty).
  double distance(const Vec3& p) const {
    double d2 = kInf;
    const Point q = P(p);
    if (!tris_.empty()) d2 = std::min(d2, ttree_.squared_distance(q));
    if (!segs_.empty()) d2 = std::min(d2, stree_.squared_distance(q));
    for (const Vec3& a : points_) d2 = std::min(d2, (p - a).squaredNorm());
    return std::sqrt(d2);
  }
  // Closest point of the kept set (p itself if empty; callers check empty()).
  Vec3 closest(const Vec3& p) const {
    double best = kInf;
    Vec3 out = p;
    const Point q = P(p);
    if (!tris_.empty()) {
      const Vec3 c = V(ttree_.closest_point(q));
      if ((c - p).squaredNorm() < best) best = (c - p).squaredNorm(), out = c;
    }
    if (!segs_.empty()) {
      const Vec3 c = V(stree_.closest_point(q));
      if ((c - p).squaredNorm() < best) best = (c - p).squaredNorm(), out = c;
    }
    for (const Vec3& a : points_)
      if ((a - p).squaredNorm() < best) best = (a - p).squaredNorm(), out = a;
    return out;
  }
  // Indices of the triangles whose box meets `box` (for culling; only on the object's set, which
  // has no slivers dropped from tris_ order... so the caller maps back through triangle()).
  void triangles_in(const CGAL::Bbox_3& box, std::vector<const Triangle*>& out) const {
    out.clear();
    if (tris_.empty()) return;
    std::vector<TriTree::Primitive_id> ids;
    ttree_.all_intersected_primitives(box, std::back_inserter(ids));
    for (auto it : ids) out.push_back(&*it);
  }
  void segments_in(const CGAL::Bbox_3& box, std::vector<const Segment*>& out) const {
    out.clear();
    if (segs_.empty()) return;
    std::vector<SegTree::Primitive_id> ids;
    stree_.all_intersected_primitives(box, std::back_inserter(ids));
    for (auto it : ids) out.push_back(&*it);
  }
  const std::vector<Vec3>& points() const { return points_; }

  // min(T, dist(segment [p, q], set)), exact up to rounding: elements farther than T from the
  // segment lie outside its box widened by T, so the tree need not be searched beyond it.
  double distance_segment(const Vec3& p, const Vec3& q, double T) const {
    if (p == q) return std::min(T, distance(p));
    const Segment s(P(p), P(q));
    double d2 = T * T;
    const CGAL::Bbox_3 box = widened(s.bbox(), T);
    for (const Triangle* t : gather_triangles(box)) d2 = std::min(d2, segment_triangle_sq(s, *t));
    for (const Segment* e : gather_segments(box)) d2 = std::min(d2, CGAL::to_double(CGAL::squared_distance(s, *e)));
    for (const Vec3& a : points_) d2 = std::min(d2, CGAL::to_double(CGAL::squared_distance(P(a), s)));
    return std::sqrt(d2);
  }
  // min(T, dist(triangle abc, set)), as above.
  double distance_triangle(const Vec3& a, const Vec3& b, const Vec3& c, double T) const {
    const Triangle q(P(a), P(b), P(c));
    double d2 = T * T;
    const CGAL::Bbox_3 box = widened(q.bbox(), T);
    for (const Triangle* t : gather_triangles(box)) d2 = std::min(d2, CGAL::to_double(CGAL::squared_distance(q, *t)));
    for (const Segment* e : gather_segments(box)) d2 = std::min(d2, segment_triangle_sq(*e, q));
    for (const Vec3& p : points_) d2 = std::min(d2, CGAL::to_double(CGAL::squared_distance(P(p), q)));
    return std::sqrt(d2);
  }

 private:
  static CGAL::Bbox_3 widened(const CGAL::Bbox_3& b, double T) {
    return CGAL::Bbox_3(b.xmin() - T, b.ymin() - T, b.zmin() - T, b.xmax() + T, b.ymax() + T, b.zmax() + T);
  }
  // Segment–triangle: 0 when they meet (exact predicate), else the nearest pair has an endpoint of
  // the segment or lies on an edge of the triangle.
  static double segment_triangle_sq(const Segment& s, const Triangle& t) {
    if (CGAL::do_intersect(s, t)) return 0;
    double d2 = std::min(CGAL::to_double(CGAL::squared_distance(s.source(), t)),
                         CGAL::to_double(CGAL::squared_distance(s.target(), t)));
    for (int k = 0; k < 3; ++k) {
      const Point &u = t.vertex(k), &v = t.vertex((k + 1) % 3);
      d2 = std::min(d2, u == v ? CGAL::to_double(CGAL::squared_distance(u, s))
                               : CGAL::to_double(CGAL::squared_distance(s, Segment(u, v))));
    }
    return d2;
  }
  std::vector<const Triangle*> gather_triangles(const CGAL::Bbox_3& box) const {
    std::vector<const Triangle*> out;
    triangles_in(box, out);
    return out;
  }
  std::vector<const Segment*> gather_segments(const CGAL::Bbox_3& box) const {
    std::vector<const Segment*> out;
    segments_in(box, out);
    return out;
  }

  std::vector<Triangle> tris_;
  std::vector<Segment> segs_;
  std::vector<Vec3> points_;
  TriTree ttree_;
  SegTree stree_;
  double slack_ = 0;
};

// Sutherland–Hodgman against the half-space {(p − o)·n ≥ 0}; exact signs of the computed plane
// distances, no widening (a face lying in a shared wedge plane is kept by one of its two sub-arcs,
// which evaluate that plane identically).
int clip_half_space(const Vec3* in, int n, const Vec3& o, const Vec3& nrm, Vec3* out) {
  int m = 0;
  for (int k = 0; k < n; ++k) {
    const Vec3& a = in[k];
    const Vec3& b = in[(k + 1) % n];
    const double da = (a - o).dot(nrm), db = (b - o).dot(nrm);
    if (da >= 0) out[m++] = a;
    if ((da >= 0) != (db >= 0)) out[m++] = a + (da / (da - db)) * (b - a);
  }
  return m;
}

// Adds T ∩ W (W = {(p−o1)·n1 ≥ 0} ∩ {(p−o2)·n2 ≥ 0}) to `set`: a fan of triangles, or the
// segment or point it degenerates to.
void add_clipped(PointSet& set, const std::array<Vec3, 3>& tri, const Vec3& o1, const Vec3& n1, const Vec3& o2,
                 const Vec3& n2) {
  std::array<Vec3, 8> buf1, buf2;
  int n = clip_half_space(tri.data(), 3, o1, n1, buf1.data());
  if (n == 0) return;
  n = clip_half_space(buf1.data(), n, o2, n2, buf2.data());
  if (n == 0) return;
  int m = 0;  // merge exact duplicates
  for (int k = 0; k < n; ++k)
    if (m == 0 || buf2[k] != buf1[m - 1]) buf1[m++] = buf2[k];
  while (m > 1 && buf1[m - 1] == buf1[0]) --m;
  if (m == 1) return set.add_point(buf1[0]);
  if (m == 2) return set.add_segment(buf1[0], buf1[1]);
  for (int k = 1; k + 1 < m; ++k) set.add_triangle(buf1[0], buf1[k], buf1[k + 1]);
}

// One backbone curve of the search: arc length [s0, s1] of a section, against its point set.
struct Curve {
  Frame F;
  double kappa = 0, s0 = 0, s1 = 0, w = 0;
  const PointSet* set = nullptr;
};

// One end disc (flat caps): centre C, in-plane axes ex, ey, radius w.
struct DiscCap {
  Vec3 C, ex, ey;
  double w = 0;
  const PointSet* set = nullptr;
};

struct Piece {  // backbone piece [a, b] of curve `curve`, distances at its ends
  int curve;
  double a, b, ga, gb;
  bool geometric = false;  // lower bound already raised by the chord-capsule bound
};
struct Cell {  // polar cell [r0, r1] × [t0, t1] of disc `disc`; value g at its middle point q
  int disc;
  double r0, r1, t0, t1, g;
  bool geometric = false;  // lower bound already raised by the exact distance to a superset
};
struct Item {
  double lb;
  std::size_t seq;
  bool is_cell;
  std::size_t idx;
  bool operator>(const Item& o) const { return lb != o.lb ? lb > o.lb : seq > o.seq; }
};

}  // namespace

struct Oracle::Impl {
  PointSet object;
  std::vector<std::array<Vec3, 3>> triangles;
  bool closed = false;
  double scale = 0;
  SurfaceMesh surface;
  std::optional<CGAL::Side_of_triangle_mesh<SurfaceMesh, K>> inside;
};

Oracle::Oracle(const TriangleMesh& mesh, bool closed) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  for (const Vec3& v : mesh.vertices) m.scale = std::max(m.scale, v.cwiseAbs().maxCoeff());
  for (const auto& t : mesh.triangles) {
    m.triangles.push_back({mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]});
    m.object.add_triangle(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
  }
  m.object.build();
  if (closed) {
    std::vector<SurfaceMesh::Vertex_index> vid;
    for (const Vec3& v : mesh.vertices) vid.push_back(m.surface.add_vertex(P(v)));
    for (const auto& t : mesh.triangles)
      if (m.surface.add_face(vid[t[0]], vid[t[1]], vid[t[2]]) == SurfaceMesh::null_face())
        throw std::invalid_argument("oracle: closed object is not a manifold surface");
    if (!CGAL::is_closed(m.surface)) throw std::invalid_argument("oracle: CGAL finds the object not closed");
    if (CGAL::Polygon_mesh_processing::does_self_intersect(m.surface))
      throw std::invalid_argument("oracle: closed object self-intersects; containment is undefined");
    m.inside.emplace(m.surface);
    // A query inside the bounding box builds its tree now, so evaluate() never builds it.
    const Eigen::AlignedBox3d box = bounding_box(mesh);
    (void)(*m.inside)(P(box.center()));
  }
  m.closed = closed;
}

Oracle::~Oracle() = default;
bool Oracle::closed() const { return impl_->closed; }
double Oracle::object_scale() const { return impl_->scale; }
std::size_t Oracle::triangles() const { return impl_->triangles.size(); }

OracleResult Oracle::evaluate(const Arm& arm, CapModel caps, const OracleOptions& opt) const {
  validate_arm(arm, caps);
  const Impl& m = *impl_;
  const ArmFrames frames = forward_kinematics(arm);
  double L = m.scale + arm.base.translation().cwiseAbs().maxCoeff(), wmax = 0;
  for (const Section& s : arm.sections) L += s.s, wmax = std::max(wmax, s.w);
  L += wmax;
  const double eta = 1e-13 * L;  // floating-point allowance of every computed distance
  const double h = opt.h * L, h_min = opt.h_min * L;
  OracleResult res;

  // §5 "Closed objects": the arm solid is connected, so inside(p_0) without surface contact
  // means the arm lies inside the object.
  if (m.closed && (*m.inside)(P(frames.start[0].translation())) == CGAL::ON_BOUNDED_SIDE) {
    res.verdict = Verdict::collide;
    res.contained = true;
    res.clearance_lo = -kInf, res.clearance_hi = kInf;
    return res;
  }

  std::vector<Curve> curves;
  std::vector<DiscCap> discs;
  std::vector<PointSet> clipped;  // flat: one set per sub-arc (stable addresses after reserve)
  double U = kInf;                // best upper bound on the clearance c
  std::size_t samples = 0;
  auto pieces_of = [&](double len) { return std::max(1, static_cast<int>(std::ceil(len / h))); };

  if (caps == CapModel::round) {
    for (std::size_t i = 0; i < arm.sections.size(); ++i)
      curves.push_back({frames.start[i], arm.sections[i].kappa, 0, arm.sections[i].s, arm.sections[i].w, &m.object});
  } else {
    // An upper bound on the flat separation: for each backbone sample with closest object point
    // y, the point of its normal disc nearest y lies in S^F.
    double U_sep = kInf;
    for (std::size_t i = 0; i < arm.sections.size() && !m.object.empty(); ++i) {
      const Section& sec = arm.sections[i];
      const int N = pieces_of(sec.s);
      for (int k = 0; k <= N; ++k) {
        const double sig = sec.s * k / N;
        const Vec3 p = backbone_point(frames.start[i], sec.kappa, sig);
        const Vec3 t = backbone_tangent(frames.start[i], sec.kappa, sig);
        const Vec3 y = m.object.closest(p);
        Vec3 r = y - p;
        r -= r.dot(t) * t;
        const double rn = r.norm();
        const Vec3 q = rn <= sec.w ? Vec3(p + r) : Vec3(p + (sec.w / rn) * r);
        U_sep = std::min(U_sep, (q - y).norm());
        ++samples;
      }
    }
    U = U_sep + eta;
    std::size_t count = 0;
    for (const Section& s : arm.sections)
      count += std::max(1, static_cast<int>(std::ceil(std::abs(s.kappa * s.s) / (M_PI / 2))));
    clipped.reserve(count);
    std::vector<const Triangle*> near_tris;
    for (std::size_t i = 0; i < arm.sections.size(); ++i) {
      const Section& sec = arm.sections[i];
      // Sub-arcs of bend ≤ 90° (any bend < 180° makes W_j a two-half-space wedge, §2).
      const int mj = std::max(1, static_cast<int>(std::ceil(std::abs(sec.kappa * sec.s) / (M_PI / 2))));
      for (int j = 0; j < mj; ++j) {
        const double a = sec.s * j / mj, b = sec.s * (j + 1) / mj;
        // Box of the sub-arc: samples at spacing ≤ h, widened by h/2 (chord ≤ arc), then by the
        // culling radius R: triangles outside it are farther than U_sep + w from Γ_j, so they
        // neither collide nor attain the clearance.
        const int N = pieces_of(b - a);
        Eigen::AlignedBox3d box;
        for (int k = 0; k <= N; ++k) box.extend(backbone_point(frames.start[i], sec.kappa, a + (b - a) * k / N));
        const double R = U_sep + sec.w + (b - a) / N / 2 + 2 * eta;
        const CGAL::Bbox_3 bb(box.min().x() - R, box.min().y() - R, box.min().z() - R, box.max().x() + R,
                              box.max().y() + R, box.max().z() + R);
        const Vec3 o1 = backbone_point(frames.start[i], sec.kappa, a);
        const Vec3 n1 = backbone_tangent(frames.start[i], sec.kappa, a);
        const Vec3 o2 = backbone_point(frames.start[i], sec.kappa, b);
        const Vec3 n2 = -backbone_tangent(frames.start[i], sec.kappa, b);
        clipped.emplace_back();
        PointSet& set = clipped.back();
        m.object.triangles_in(bb, near_tris);
        for (const Triangle* t : near_tris)
          add_clipped(set, {V(t->vertex(0)), V(t->vertex(1)), V(t->vertex(2))}, o1, n1, o2, n2);
        std::vector<const Segment*> near_segs;
        m.object.segments_in(bb, near_segs);
        for (const Segment* s : near_segs) {
          std::array<Vec3, 8> b1, b2;
          b1[0] = V(s->source()), b1[1] = V(s->target());
          int n = clip_half_space(b1.data(), 2, o1, n1, b2.data());
          n = n ? clip_half_space(b2.data(), n, o2, n2, b1.data()) : 0;
          if (n >= 2) set.add_segment(b1[0], b1[1]);
          if (n == 1) set.add_point(b1[0]);
        }
        for (const Vec3& p : m.object.points())
          if ((p - o1).dot(n1) >= 0 && (p - o2).dot(n2) >= 0) set.add_point(p);
        if (set.empty()) continue;
        set.build();
        curves.push_back({frames.start[i], sec.kappa, a, b, sec.w, &set});
      }
      for (const Frame* f : {&frames.start[i], &frames.tip[i]})
        discs.push_back({f->translation(), f->linear().col(0), f->linear().col(1), sec.w, &m.object});
    }
  }

  // Best-first bisection (§5 "Decision" and "certified interval search").
  std::vector<Piece> pieces;
  std::vector<Cell> cells;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
  std::size_t seq = 0;
  double floor_lb = kInf;  // lower bounds of pieces too small to split
  auto g_curve = [&](const Curve& c, double s) {
    ++samples;
    return c.set->distance(backbone_point(c.F, c.kappa, s));
  };
  // A child inherits its parent's lower bound (it is a subset).
  auto push_piece = [&](const Piece& p, double parent_lb) {
    const Curve& c = curves[p.curve];
    const double lb = std::max(parent_lb, (p.ga + p.gb - (p.b - p.a)) / 2 - c.set->slack() - c.w);
    pieces.push_back(p);
    heap.push({lb, seq++, false, pieces.size() - 1});
  };
  // Polar cells, so that cells along the rim hug it to second order in the angle (see below). The
  // value is taken on the cell's outer arc, so the rim itself, where disc minima usually lie, is sampled.
  auto push_cell = [&](int d, double r0, double r1, double t0, double t1, double parent_lb) {
    const DiscCap& D = discs[d];
    const double tm = (t0 + t1) / 2;
    ++samples;
    const double g = D.set->distance(D.C + r1 * std::cos(tm) * D.ex + r1 * std::sin(tm) * D.ey);
    U = std::min(U, g);
    // Any cell point is within r1 − r0 radially plus r1·(t1 − t0)/2 along its circle of q.
    const double r = (r1 - r0) + r1 * (t1 - t0) / 2;
    cells.push_back({d, r0, r1, t0, t1, g});
    heap.push({std::max(parent_lb, g - D.set->slack() - r), seq++, true, cells.size() - 1});
  };
  for (std::size_t c = 0; c < curves.size(); ++c) {
    const Curve& cv = curves[c];
    const int N = pieces_of(cv.s1 - cv.s0);
    double prev = g_curve(cv, cv.s0);
    U = std::min(U, prev - cv.w);
    for (int k = 1; k <= N; ++k) {
      const double a = cv.s0 + (cv.s1 - cv.s0) * (k - 1) / N, b = k == N ? cv.s1 : cv.s0 + (cv.s1 - cv.s0) * k / N;
      const double gb = g_curve(cv, b);
      U = std::min(U, gb - cv.w);
      push_piece({static_cast<int>(c), a, b, prev, gb}, -kInf);
      prev = gb;
    }
  }
  for (std::size_t d = 0; d < discs.size(); ++d)
    for (int k = 0; k < 8; ++k) push_cell(static_cast<int>(d), 0, discs[d].w, k * M_PI / 4, (k + 1) * M_PI / 4, -kInf);

  double LB = kInf;
  for (;;) {
    LB = std::min(floor_lb, heap.empty() ? kInf : heap.top().lb);
    const bool hit = U + eta <= 0, miss = LB - eta > 0;
    if (hit && opt.stop_at_collision) break;
    if ((hit || miss) && opt.decision_only) break;
    const double tol = opt.tolerance_abs * L + opt.tolerance_rel * std::abs(U);
    if ((hit || miss) && U - LB <= tol) break;
    if (heap.empty() || samples >= opt.max_samples) break;
    const Item it = heap.top();
    heap.pop();
    // Before splitting an item, raise its lower bound once with an exact distance to a superset
    // (second order, so flat stretches such as a face parallel to the arm resolve at once). Only
    // items reaching the top pay for it; elements farther than T cannot matter.
    if (it.is_cell ? !cells[it.idx].geometric : !pieces[it.idx].geometric) {
      double geo = -kInf;
      if (!it.is_cell) {
        Piece& p = pieces[it.idx];
        p.geometric = true;
        const Curve& cv = curves[p.curve];
        const double len = p.b - p.a, phi = std::abs(cv.kappa) * len / 2;
        if (phi <= M_PI / 4) {  // the arc lies within its sagitta of the chord
          const double sagitta = len / 2 * std::sin(phi / 2) * sinc(phi / 2);
          const double T = U + cv.w + tol + sagitta;
          geo = cv.set->distance_segment(backbone_point(cv.F, cv.kappa, p.a), backbone_point(cv.F, cv.kappa, p.b), T) -
                sagitta - cv.set->slack() - cv.w;
        }
      } else {
        Cell& c = cells[it.idx];
        c.geometric = true;
        // Superset of the cell: the trapezoid with the inner chord and the outer edge tangent to
        // the rim circle r1 at the middle angle (corners at r1 / cos(Δt/2)).
        const DiscCap& D = discs[c.disc];
        const double R1 = c.r1 / std::cos((c.t1 - c.t0) / 2);
        auto at = [&](double r, double t) { return Vec3(D.C + r * std::cos(t) * D.ex + r * std::sin(t) * D.ey); };
        const Vec3 A = at(c.r0, c.t0), B = at(R1, c.t0), C = at(R1, c.t1), E = at(c.r0, c.t1);
        const double T = U + tol;
        geo = D.set->distance_triangle(A, B, C, T);
        if (c.r0 > 0) geo = std::min(geo, D.set->distance_triangle(A, C, E, T));
        geo -= D.set->slack();
      }
      if (geo > it.lb) {
        heap.push({geo, it.seq, it.is_cell, it.idx});
        continue;
      }
    }
    if (!it.is_cell) {
      const Piece p = pieces[it.idx];
      if (p.b - p.a <= h_min) {
        floor_lb = std::min(floor_lb, it.lb);
        continue;
      }
      const Curve& cv = curves[p.curve];
      const double mid = (p.a + p.b) / 2, gm = g_curve(cv, mid);
      U = std::min(U, gm - cv.w);
      push_piece({p.curve, p.a, mid, p.ga, gm}, it.lb);
      push_piece({p.curve, mid, p.b, gm, p.gb}, it.lb);
    } else {
      const Cell c = cells[it.idx];
      if (std::max(c.r1 - c.r0, c.r1 * (c.t1 - c.t0)) <= h_min) {
        floor_lb = std::min(floor_lb, it.lb);
        continue;
      }
      // Split the longer side only, so cells stay about square.
      if (c.r1 - c.r0 > c.r1 * (c.t1 - c.t0)) {
        const double rm = (c.r0 + c.r1) / 2;
        push_cell(c.disc, c.r0, rm, c.t0, c.t1, it.lb);
        push_cell(c.disc, rm, c.r1, c.t0, c.t1, it.lb);
      } else {
        const double tm = (c.t0 + c.t1) / 2;
        push_cell(c.disc, c.r0, c.r1, c.t0, tm, it.lb);
        push_cell(c.disc, c.r0, c.r1, tm, c.t1, it.lb);
      }
    }
  }
  res.samples = samples;
  res.clearance_lo = LB - eta;
  res.clearance_hi = U + eta;
  res.verdict = res.clearance_hi <= 0 ? Verdict::collide : res.clearance_lo > 0 ? Verdict::free : Verdict::unresolved;
  res.lo = std::max(0.0, res.clearance_lo);
  res.hi = std::max(0.0, res.clearance_hi);
  return res;
}

}  // namespace cdecom
