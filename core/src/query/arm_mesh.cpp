// Whole-arm queries (design note §4.4 collision tests, §4.5 traversal, §5 containment).
//
// Per (section, triangle) the exact tests are: round, min_j dist(Γ_j, T) ≤ w; flat, by (I1),
// min_j dist(Γ_j, T ∩ W_j) ≤ w, and for the clearance also the two end discs (§4.4 "Flat
// clearance"). Every pruning test is a lower bound compared against w + ε (boolean) or the best
// clearance so far (distance), so the BVH answers equal the brute-force ones.
#include "cdecom/query/arm_mesh.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <utility>

#include "cdecom/clip/wedge_triangle.h"
#include "cdecom/distance/disc_triangle.h"
#include "cdecom/distance/point_solid.h"
#include "cdecom/distance/point_subarc.h"
#include "cdecom/distance/point_triangle.h"
#include "cdecom/distance/segment_triangle.h"
#include "cdecom/distance/subarc_triangle.h"
#include "cdecom/kinematics/forward.h"
#include "cdecom/mesh/topology.h"
#include "cdecom/query/point_in_mesh.h"
#include "pieces_box.h"
#include "surface_search.h"

namespace cdecom {

ExactObject prepare_object(TriangleMesh mesh) {
  ExactObject o;
  o.closed = analyze_topology(mesh).closed();
  for (const Vec3& v : mesh.vertices) o.max_abs_coord = std::max(o.max_abs_coord, v.cwiseAbs().maxCoeff());
  o.bvh = ObjectBVH(mesh);
  o.mesh = std::move(mesh);
  return o;
}

std::size_t PreparedArm::bytes() const {
  return sizeof(*this) + arcs.capacity() * sizeof(SubArc) + sections.capacity() * sizeof(SectionData) +
         pieces.capacity() * sizeof(PieceSpheres) + arc_spheres.capacity() * sizeof(Sphere) +
         capsules.capacity() * sizeof(Capsule);
}

namespace {

// prepare_arm in two steps. The frames: validation, kinematics, sub-arcs, section boxes and discs,
// the scale; the piece storage sized but not filled.
void prepare_frames(const Arm& arm, CapModel caps, PreparedArm& out) {
  validate_arm(arm, caps);
  out.caps = caps;
  out.arcs.clear();
  out.sections.clear();
  // The kinematics section by section (forward_kinematics' frames, bit for bit): each section's
  // sub-arcs give its tip, the next one's start.
  Frame tip = arm.base;
  double max_w = 0, length = 0;
  for (std::size_t i = 0; i < arm.sections.size(); ++i) {
    const Section& sec = arm.sections[i];
    PreparedArm::SectionData d;
    d.first_arc = static_cast<int>(out.arcs.size());
    tip = append_subarcs(section_start_frame(tip, sec.phi), sec, static_cast<int>(i), out.arcs);
    d.arc_count = static_cast<int>(out.arcs.size()) - d.first_arc;
    d.w = sec.w;
    d.backbone_box.setEmpty();  // the union of the sub-arcs' exact boxes (no trigonometry)
    for (std::size_t a = static_cast<std::size_t>(d.first_arc); a < out.arcs.size(); ++a)
      d.backbone_box.extend(subarc_backbone_box(out.arcs[a]));
    d.start = start_disc(out.arcs[d.first_arc]);
    d.end = end_disc(out.arcs.back());
    out.sections.push_back(d);
    max_w = std::max(max_w, sec.w);
    length += sec.s;
  }
  out.pieces.resize(out.arcs.size());
  out.capsules.resize(out.arcs.size() * PreparedArm::kPiecesPerArc);
  out.arc_spheres.resize(out.arcs.size());
  out.base_point = arm.base.translation();
  out.scale = out.base_point.cwiseAbs().maxCoeff() + length + max_w;
}

// The culling bounds of section si: its circle; its sub-arcs' spheres, and their pieces' capsules and spheres.
void prepare_section_bounds(PreparedArm& out, int si) {
  PreparedArm::SectionData& d = out.sections[static_cast<std::size_t>(si)];
  d.circle = section_circle(out.arcs[static_cast<std::size_t>(d.first_arc)]);
  const SubArc& last = out.arcs[static_cast<std::size_t>(d.first_arc + d.arc_count - 1)];
  PieceShape shape;  // the section's sub-arcs share κ and ℓ
  piece_shape(last.kappa, last.len, PreparedArm::kPiecesPerArc, shape);
  for (int a = d.first_arc; a < d.first_arc + d.arc_count; ++a) {
    const auto ua = static_cast<std::size_t>(a);
    out.arc_spheres[ua] = subarc_sphere(out.arcs[ua]);
    // Piece spheres about the capsules' chord midpoints. Their radius is half the exact chord, the
    // same for every piece, rather than half each computed chord's length (no square roots): the
    // true piece lies in the ball of its true chord; the computed ends are off by the recurrence
    // error (slack) and the rounding of the frames (10⁻¹⁵ of the coordinates).
    Capsule* caps_a = &out.capsules[ua * PreparedArm::kPiecesPerArc];
    subarc_piece_capsules(out.arcs[ua], shape, caps_a);
    PreparedArm::PieceSpheres& ps = out.pieces[ua];
    const double half_chord = 0.5 * shape.chord * (1 + 1e-15) + shape.slack;
    for (int k = 0; k < PreparedArm::kPiecesPerArc; ++k) {
      const Vec3 centre = 0.5 * (caps_a[k].a + caps_a[k].b);
      ps.x[k] = centre.x(), ps.y[k] = centre.y(), ps.z[k] = centre.z();
      ps.r[k] = half_chord + 1e-15 * centre.cwiseAbs().maxCoeff();
    }
  }
}

// Does the object tree's root box leave section s out of reach (w + ε)? The BVH collide's first
// test of every section, so a section it dismisses is never read further.
bool section_beyond_root(const PreparedArm::SectionData& s, const ObjectBVH& bvh, double eps) {
  const double reach = s.w + eps;
  return squared_distance_box_box(bvh.nodes()[0].lo, bvh.nodes()[0].hi, s.backbone_box.min(),
                                  s.backbone_box.max()) > reach * reach;
}

}  // namespace

void prepare_arm(const Arm& arm, CapModel caps, PreparedArm& out) {
  prepare_frames(arm, caps, out);
  for (int i = 0; i < static_cast<int>(out.sections.size()); ++i) prepare_section_bounds(out, i);
}

PreparedArm prepare_arm(const Arm& arm, CapModel caps) {
  PreparedArm p;
  prepare_arm(arm, caps, p);
  return p;
}

double contact_tolerance(const PreparedArm& arm, const ExactObject& object) {
  return 1e-12 * (object.max_abs_coord + arm.scale);
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kPieces = PreparedArm::kPiecesPerArc;

struct Tri {
  const Vec3* v;
  Vec3 lo, hi;
  const TriangleAxes& ax;  // unit normal and edge axes (all 0 for a zero-area triangle: they never prune)
  int index;               // in the source mesh
};

// Referenced, not copied: on a large object the copies cost more in cache misses than they save.
Tri make_tri(const Vec3* v, int index, const TriangleAxes& ax) {
  return {v, v[0].cwiseMin(v[1]).cwiseMin(v[2]), v[0].cwiseMax(v[1]).cwiseMax(v[2]), ax, index};
}
// A triangle of the object tree: its axes were computed with the tree.
Tri tree_tri(const ObjectBVH& bvh, int k) {
  const auto slot = static_cast<std::size_t>(k);
  return make_tri(bvh.corners(slot), bvh.original_index(slot), bvh.axes(slot));
}
const TriangleAxes kNoAxes{};  // for the unculled brute-force reference, which never reads them

// Distance from the triangle's plane: a lower bound on the distance to the triangle.
inline double plane_distance(const Tri& t, const Vec3& p) { return std::abs(t.ax.normal.dot(p - t.v[0])); }

// Is the point at least `cut` outside one of the triangle's edge lines (in-plane separating axes)?
inline bool beyond_an_edge(const Tri& t, const Vec3& p, double cut) {
  for (int k = 0; k < 3; ++k)
    if (t.ax.edge_out[k].dot(p - t.v[k]) >= cut) return true;
  return false;
}

constexpr unsigned kAllPieces = (1u << kPieces) - 1;

// What the culling bounds say of sub-arc a against a triangle: farther than the bound, maybe
// nearer, or certainly within a given distance (arc_reach below).
enum class Reach { beyond, maybe, within };

// Can sub-arc a come closer than `bound` to the triangle (backbone distance)? `beyond` only when
// certain, from lower bounds in increasing cost: the sub-arc sphere against the triangle's box,
// plane and edge lines, then each piece in `pieces` (bit k: piece k of the sub-arc): its sphere
// against the box, its chord capsule against the plane and the edge lines, then against the
// triangle (off by at most the sagitta, §4.5 "split further for the bounding volumes only").
// Rounding in the axis tests is ~1e-16 of the coordinates, far below the radii's slack (PieceShape).
//
// `within` when the first piece found nearer also proves dist(Γ, T ∩ W) ≤ `within` (ArcWithin):
// every chord point lies within the sagitta of the arc, so the triangle point q nearest the chord
// is within d + sagitta of Γ (d the chord–triangle distance); with flat caps q must also lie in
// the sub-arc's wedge W, which it does when d + margin stays below both chord ends' heights over
// W's two planes (heights are affine along the chord; W is their half-spaces' intersection, bend
// ≤ π/2). A boolean query then skips the wedge clipping and the kernel.
struct ArcWithin {
  double distance = -kInf;  // -inf: never certain (the clearance search)
  bool flat = false;
  double margin = 0;  // above the rounding of the heights and of d (the contact tolerance)
};
Reach arc_reach(const PreparedArm& arm, int a, const Tri& t, double bound, unsigned pieces, const ArcWithin& within) {
  const Sphere& whole = arm.arc_spheres[a];
  const double reach = bound + whole.radius;
  if (squared_distance_point_box(whole.centre, t.lo, t.hi) >= reach * reach) return Reach::beyond;
  if (plane_distance(t, whole.centre) >= reach) return Reach::beyond;
  if (beyond_an_edge(t, whole.centre, reach)) return Reach::beyond;
  const PreparedArm::PieceSpheres& ps = arm.pieces[a];
  double d2[kPieces];
  detail::piece_box_squared_distances(ps, t.lo, t.hi, pieces, d2);
  for (; pieces; pieces &= pieces - 1) {
    const int b = __builtin_ctz(pieces);
    const double cut = bound + ps.r[b];
    if (d2[b] >= cut * cut) continue;
    const Capsule& c = arm.capsules[a * kPieces + b];
    // Both chord ends on one side of the plane, farther than bound + sagitta: the piece is too.
    const double ha = t.ax.normal.dot(c.a - t.v[0]), hb = t.ax.normal.dot(c.b - t.v[0]);
    if ((ha > 0) == (hb > 0) && std::min(std::abs(ha), std::abs(hb)) - c.radius >= bound) continue;
    // Both chord ends beyond one edge line by bound + sagitta: so is the piece (half-planes are convex).
    bool beyond = false;
    for (int e = 0; e < 3 && !beyond; ++e) {
      const Vec3& m = t.ax.edge_out[e];
      beyond = std::min(m.dot(c.a - t.v[e]), m.dot(c.b - t.v[e])) - c.radius >= bound;
    }
    if (beyond) continue;
    const double d = distance_segment_triangle(c.a, c.b, t.v, t.ax, ha, hb);
    if (d - c.radius >= bound) continue;
    if (!(d + c.radius <= within.distance)) return Reach::maybe;
    if (!within.flat) return Reach::within;
    const SubArc& arc = arm.arcs[a];
    const double h = std::min({(c.a - arc.B0).dot(arc.t0), (c.b - arc.B0).dot(arc.t0), (arc.B2 - c.a).dot(arc.t1),
                               (arc.B2 - c.b).dot(arc.t1)});
    return d + within.margin <= h ? Reach::within : Reach::maybe;
  }
  return Reach::beyond;
}

// dist(Γ, T ∩ W) for sub-arc `arc` (§4.4), +inf when T misses the wedge; closest pair out. Only
// distances ≤ upper matter (the kernel's cut): above it the value is only known to exceed upper;
// with first_below, any pair ≤ upper ends the search (a boolean needs no minimum).
double clipped_distance(const SubArc& arc, const Vec3* v, WedgeSide side, double eps, double upper, bool first_below,
                        Vec3& pa, Vec3& pt) {
  if (side == WedgeSide::outside) return kInf;
  if (side == WedgeSide::inside) {
    const SubArcTriangleResult r = distance_subarc_triangle(arc, v[0], v[1], v[2], upper, first_below);
    pa = r.on_arc, pt = r.on_triangle;
    return r.distance;
  }
  const ClippedPolygon poly = clip_triangle_wedge(arc, v[0], v[1], v[2], eps);
  if (poly.n == 0) return kInf;
  if (poly.n == 1) {
    const PointSubArcResult r = distance_point_subarc(poly.v[0], arc);
    pa = r.on_arc, pt = poly.v[0];
    return r.distance;
  }
  double best = kInf;
  auto take = [&](const Vec3& a, const Vec3& b, const Vec3& c) {
    // The cut tightens to the best so far: a later piece only matters if it is nearer.
    const SubArcTriangleResult r = distance_subarc_triangle(arc, a, b, c, std::min(upper, best), first_below);
    if (r.distance < best) best = r.distance, pa = r.on_arc, pt = r.on_triangle;
  };
  // A segment becomes a zero-area triangle without a zero-length edge (§4.3 degenerate path).
  if (poly.n == 2) take(poly.v[0], 0.5 * (poly.v[0] + poly.v[1]), poly.v[1]);
  for (int k = 1; k + 1 < poly.n && best > 0 && !(first_below && best <= upper); ++k)
    take(poly.v[0], poly.v[k], poly.v[k + 1]);
  return best;
}

// Does section s meet triangle t (backbone within w + ε, §4.4)? Sub-arcs [a0, a1) of it, and with
// cull the section's circle first (arc_circle.h), then only the pieces in `near` (bit
// kPieces·(a − a0) + k: piece k of sub-arc a), culled against cut = nextafter(w + ε, +∞)
// (computed once per section by the caller).
bool section_collides(const PreparedArm& arm, const PreparedArm::SectionData& s, const Tri& t, double eps,
                      bool cull, int a0, int a1, std::uint64_t near, double cut) {
  if (cull && circle_beyond_triangle(s.circle, t.v, t.ax, cut)) return false;  // before any sub-arc
  const double reach = s.w + eps;
  const bool flat = arm.caps == CapModel::flat;
  for (int a = a0; a < a1; ++a) {
    const unsigned pieces = static_cast<unsigned>(near >> (kPieces * (a - a0))) & kAllPieces;
    if (cull && !pieces) continue;
    const SubArc& arc = arm.arcs[a];
    // The wedge test first: on a contact the pieces near a triangle beyond this sub-arc's wedge
    // would cost a segment–triangle distance each and prove nothing (teapot contacts 2.40 ->
    // 2.20 us, free configurations +1 %: they rarely get past the circle).
    const WedgeSide side = flat ? classify_triangle_wedge(arc, t.v[0], t.v[1], t.v[2], eps) : WedgeSide::inside;
    if (side == WedgeSide::outside) continue;
    if (cull) {
      const Reach r = arc_reach(arm, a, t, cut, pieces, {s.w, flat, eps});
      if (r == Reach::beyond) continue;
      if (r == Reach::within) return true;
    }
    Vec3 pa, pt;
    if (clipped_distance(arc, t.v, side, eps, reach, true, pa, pt) <= reach) return true;
  }
  return false;
}
bool section_collides(const PreparedArm& arm, const PreparedArm::SectionData& s, const Tri& t, double eps) {
  return section_collides(arm, s, t, eps, false, s.first_arc, s.first_arc + s.arc_count, ~std::uint64_t{0}, 0.0);
}

using Best = detail::SurfaceBest;

// Offer a backbone pair at backbone distance d for a section of radius w.
void offer_tube(Best& best, double d, double w, const Vec3& pa, const Vec3& pt, int section, int triangle) {
  const double c = std::max(0.0, d - w);
  if (!(c < best.clearance)) return;
  best.clearance = c, best.section = section, best.triangle = triangle, best.on_object = pt;
  // The arm point is on the tube wall towards the object; for c = 0 the object point is inside.
  best.on_arm = c > 0 ? Vec3(pa + (w / d) * (pt - pa)) : pt;
}

// When the clearance search's costlier bounds start (section_clearance, surface_search): after
// this many kernel pairs and node expansions of a query.
constexpr int kBoundsAfterPairs = 16;
constexpr int kSpheresAfterNodes = 64;

// Clearance between section s and triangle t, offered to `best` (§4.4 "Flat clearance"); with
// cull, pruned by the section's circle against best + w, and once the query has given the kernel
// kBoundsAfterPairs pairs, by the sub-arcs' sphere and piece bounds (arc_reach) too. A typical
// query gives it about 6 pairs, most of which improve the best: there the bounds rejected few and
// cost more time than they spared (teapot distance median 10.9 → 9.8 µs without them). A query
// past 16 lies among many near triangles, where the bounds pay (69k bunny mean 34.9 → 31.6 µs).
void section_clearance(const PreparedArm& arm, int si, const Tri& t, double eps, bool cull, Best& best) {
  const PreparedArm::SectionData& s = arm.sections[si];
  // Beyond best + w from the circle, the tube is beyond best, and so are the end discs (each
  // within w of a backbone point).
  if (cull && circle_beyond_triangle(s.circle, t.v, t.ax, best.clearance + s.w)) return;
  const bool flat = arm.caps == CapModel::flat;
  for (int a = s.first_arc; a < s.first_arc + s.arc_count; ++a) {
    const SubArc& arc = arm.arcs[a];
    const WedgeSide side = flat ? classify_triangle_wedge(arc, t.v[0], t.v[1], t.v[2], eps) : WedgeSide::inside;
    if (side == WedgeSide::outside) continue;
    if (cull && best.kernel_pairs >= kBoundsAfterPairs &&
        arc_reach(arm, a, t, best.clearance + s.w, kAllPieces, {}) == Reach::beyond)
      continue;
    ++best.kernel_pairs;
    Vec3 pa, pt;
    // Only d with max(0, d − w) < best.clearance can be offered; the cut sits a little above
    // best + w (10⁻¹⁴ relative, far above the sum's rounding) so that rounding never hides one.
    const double upper = (best.clearance + s.w) * (1 + 1e-14);
    const double d = clipped_distance(arc, t.v, side, eps, upper, false, pa, pt);
    if (d < kInf) offer_tube(best, d, s.w, pa, pt, si, t.index);
  }
  if (!flat) return;
  // End discs. A point outside every wedge but on the section's side of the start plane is
  // nearer D(s) than D(0) (§2), so a triangle wholly on that side skips D(0), and likewise for
  // D(s); a triangle beyond the disc's sphere cannot improve either.
  const Disc* discs[2] = {&s.start, &s.end};
  for (int e = 0; e < 2; ++e) {
    const Disc& disc = *discs[e];
    if (cull) {
      const double sgn = e == 0 ? 1.0 : -1.0;
      bool beyond = true;
      for (int k = 0; k < 3 && beyond; ++k) beyond = sgn * (t.v[k] - disc.centre).dot(disc.normal) >= 0;
      if (beyond) continue;
      if (distance_point_triangle(disc.centre, t.v[0], t.v[1], t.v[2]) - disc.radius >= best.clearance) continue;
    }
    const DiscTriangleResult r = distance_disc_triangle(disc, t.v[0], t.v[1], t.v[2], best.clearance);
    if (r.distance < best.clearance) {
      best.clearance = r.distance, best.section = si, best.triangle = t.index;
      best.on_arm = r.on_disc, best.on_object = r.on_triangle;
    }
  }
}

// Lower bound on the clearance of the node box against the whole arm (§4.5): per section the
// largest of the backbone-AABB bound, the circle bound (arc_circle.h) and, with_spheres, the
// sub-arc spheres' bound, minimised over sections. The piece spheres are left to the triangles:
// with the circle, tightening node bounds by them cost more than it saved (callgrind, every
// benchmark scene).
double node_lower_bound(const PreparedArm& arm, const Vec3& lo, const Vec3& hi, double best, bool with_spheres) {
  double lb = kInf;
  for (const PreparedArm::SectionData& s : arm.sections) {
    // Squared comparisons first: most sections and sub-arcs are dismissed without a sqrt.
    const double cap = std::min(lb, best) + s.w;
    if (!(cap > 0)) continue;  // this section's bound is ≥ −w, so it cannot lower lb
    const double box2 = squared_distance_box_box(lo, hi, s.backbone_box.min(), s.backbone_box.max());
    if (box2 >= cap * cap) continue;
    const double lb_circle = circle_box_lower_bound(s.circle, lo, hi);
    if (lb_circle >= cap) continue;
    // The section's bound is the largest of the three: once the spheres' falls to the other two,
    // no further sub-arc can change it.
    const double floor = std::max(std::sqrt(box2), lb_circle);
    double lb_sph = with_spheres ? cap : floor;  // in backbone units; values ≥ cap cannot lower lb
    for (int a = s.first_arc; a < s.first_arc + s.arc_count && lb_sph > floor; ++a) {
      const Sphere& whole = arm.arc_spheres[a];
      const double ra = lb_sph + whole.radius;
      const double d2w = squared_distance_point_box(whole.centre, lo, hi);
      if (d2w >= ra * ra) continue;
      lb_sph = std::max(0.0, std::sqrt(d2w) - whole.radius);
    }
    if (lb_sph >= cap) continue;
    lb = std::min(lb, std::max(floor, lb_sph) - s.w);
  }
  return lb;
}

}  // namespace

namespace detail {

bool inside_closed(const PreparedArm& arm, const ExactObject& object, const QueryOptions& options) {
  if (!object.closed || !options.containment) return false;
  return options.traversal == Traversal::bvh ? point_in_closed_mesh(arm.base_point, object.bvh)
                                             : point_in_closed_mesh(arm.base_point, object.mesh);
}

}  // namespace detail

using detail::inside_closed;

namespace {

// Does section s meet the object tree (§4.5 traversal)? Its sub-arcs in groups whose pieces fit a
// 64-bit mask, each group one descent. The callers have checked section_beyond_root, what the
// root's test would say first.
bool section_meets_tree(const PreparedArm& arm, const PreparedArm::SectionData& s, const ObjectBVH& bvh, double eps) {
  const auto& nodes = bvh.nodes();
  // A descent carries the set of its pieces still near the node (one bit each, so groups of at
  // most 64 / kPieces sub-arcs): a child tests only the pieces its parent kept (§4.5).
  constexpr int kArcsPerGroup = 64 / kPieces;
  struct Entry {
    int node;
    std::uint64_t near;
  };
  Entry stack[128];
  const double reach = s.w + eps, cut = std::nextafter(reach, kInf);
  const Vec3 blo = s.backbone_box.min(), bhi = s.backbone_box.max();
  for (int a0 = s.first_arc; a0 < s.first_arc + s.arc_count; a0 += kArcsPerGroup) {
    const int a1 = std::min(a0 + kArcsPerGroup, s.first_arc + s.arc_count);
    const int bits = kPieces * (a1 - a0);
    // The tests of a node against the pieces its parent kept: the pieces still near it, and
    // how deep the nearest one reaches into it (d² − r², smaller first: a contact, when there
    // is one, is found sooner; a free configuration visits the same nodes either way).
    const auto test = [&](int ni, std::uint64_t parent, double& score) {
      const ObjectBVH::Node& node = nodes[ni];
      score = kInf;
      // Prune by the section's tube AABB, then by its culling spheres (§4.5).
      if (squared_distance_box_box(node.lo, node.hi, blo, bhi) > reach * reach) return std::uint64_t{0};
      std::uint64_t near = 0;
      for (int a = a0; a < a1; ++a) {
        const int shift = kPieces * (a - a0);
        unsigned pieces = static_cast<unsigned>(parent >> shift) & kAllPieces;
        if (!pieces) continue;
        const double ra = arm.arc_spheres[a].radius + reach;
        if (squared_distance_point_box(arm.arc_spheres[a].centre, node.lo, node.hi) > ra * ra) continue;
        const PreparedArm::PieceSpheres& ps = arm.pieces[a];
        double d2[kPieces];
        detail::piece_box_squared_distances(ps, node.lo, node.hi, pieces, d2);
        for (; pieces; pieces &= pieces - 1) {
          const int b = __builtin_ctz(pieces);
          const double r = ps.r[b] + reach;
          const double depth = d2[b] - r * r;
          if (depth <= 0) near |= std::uint64_t{1} << (shift + b), score = std::min(score, depth);
        }
      }
      return near;
    };
    double score;
    const std::uint64_t root = test(0, bits == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << bits) - 1, score);
    if (!root) continue;
    int top = 0;
    stack[top++] = {0, root};
    while (top > 0) {
      const Entry e = stack[--top];
      const ObjectBVH::Node& node = nodes[e.node];
      if (!node.leaf()) {
        double sl, sr;
        const std::uint64_t nl = test(node.first, e.near, sl), nr = test(node.first + 1, e.near, sr);
        const bool left_first = sl <= sr;  // pushed last, popped first
        if (nl && !left_first) stack[top++] = {node.first, nl};
        if (nr) stack[top++] = {node.first + 1, nr};
        if (nl && left_first) stack[top++] = {node.first, nl};
        continue;
      }
      for (int k = node.first; k < node.first + node.count; ++k) {
        const Tri t = tree_tri(bvh, k);
        if (squared_distance_box_box(t.lo, t.hi, blo, bhi) > reach * reach) continue;
        if (section_collides(arm, s, t, eps, true, a0, a1, e.near, cut)) return true;
      }
    }
  }
  return false;
}

}  // namespace

bool collide(const PreparedArm& arm, const ExactObject& object, const QueryOptions& options) {
  const double eps = contact_tolerance(arm, object);
  if (options.traversal == Traversal::brute_force) {
    const TriangleMesh& m = object.mesh;
    for (std::size_t ti = 0; ti < m.triangles.size(); ++ti) {
      const auto& tr = m.triangles[ti];
      const Vec3 v[3] = {m.vertices[tr[0]], m.vertices[tr[1]], m.vertices[tr[2]]};
      const Tri t = make_tri(v, static_cast<int>(ti), kNoAxes);
      for (const auto& s : arm.sections)
        if (section_collides(arm, s, t, eps)) return true;
    }
    return inside_closed(arm, object, options);
  }
  const ObjectBVH& bvh = object.bvh;
  if (!bvh.empty())
    for (const auto& s : arm.sections)
      if (!section_beyond_root(s, bvh, eps) && section_meets_tree(arm, s, bvh, eps)) return true;
  return inside_closed(arm, object, options);
}

bool collide(const Arm& arm, CapModel caps, const ExactObject& object, const QueryOptions& options) {
  thread_local PreparedArm prepared;
  prepare_frames(arm, caps, prepared);
  if (options.traversal == Traversal::brute_force || object.bvh.empty()) {
    for (int i = 0; i < static_cast<int>(prepared.sections.size()); ++i) prepare_section_bounds(prepared, i);
    return collide(prepared, object, options);
  }
  // Each section's bounds are built just before its descent, and only when the tree's root box
  // is within its reach (section_beyond_root, the descent's first test): a contact found in one
  // section spares the later sections' bounds. This partial arm never leaves this function.
  const double eps = contact_tolerance(prepared, object);
  for (int i = 0; i < static_cast<int>(prepared.sections.size()); ++i) {
    const PreparedArm::SectionData& s = prepared.sections[static_cast<std::size_t>(i)];
    if (section_beyond_root(s, object.bvh, eps)) continue;
    prepare_section_bounds(prepared, i);
    if (section_meets_tree(prepared, s, object.bvh, eps)) return true;
  }
  return inside_closed(prepared, object, options);
}

namespace detail {

SurfaceBest surface_search(const PreparedArm& arm, const ExactObject& object, const QueryOptions& options,
                           double start, bool stop_below_start, int seed_triangle) {
  const double eps = contact_tolerance(arm, object);
  Best best;
  best.clearance = start;
  // Running: neither a contact (≤ ε) nor, when asked, a clearance below the start was found.
  const auto running = [&]() { return best.clearance > eps && !(stop_below_start && best.clearance < start); };
  const int nsec = static_cast<int>(arm.sections.size());
  // Temporal coherence: the seed's clearance is a real candidate, so starting from it only tightens
  // the pruning; the search below still finds the minimum (equal value; among ties the pair may differ).
  if (seed_triangle >= 0 && static_cast<std::size_t>(seed_triangle) < object.mesh.triangles.size()) {
    const auto& tr = object.mesh.triangles[static_cast<std::size_t>(seed_triangle)];
    const Vec3 v[3] = {object.mesh.vertices[tr[0]], object.mesh.vertices[tr[1]], object.mesh.vertices[tr[2]]};
    const TriangleAxes axes = triangle_axes(v[0], v[1], v[2]);
    const Tri t = make_tri(v, seed_triangle, axes);
    for (int si = 0; si < nsec && running(); ++si) section_clearance(arm, si, t, eps, true, best);
  }
  if (options.traversal == Traversal::brute_force) {
    const TriangleMesh& m = object.mesh;
    for (std::size_t ti = 0; ti < m.triangles.size() && running(); ++ti) {
      const auto& tr = m.triangles[ti];
      const Vec3 v[3] = {m.vertices[tr[0]], m.vertices[tr[1]], m.vertices[tr[2]]};
      const Tri t = make_tri(v, static_cast<int>(ti), kNoAxes);
      for (int si = 0; si < nsec; ++si) section_clearance(arm, si, t, eps, false, best);
    }
  } else if (!object.bvh.empty()) {
    const ObjectBVH& bvh = object.bvh;
    const auto& nodes = bvh.nodes();
    // Best-first on the §4.5 lower bound; the heap storage is reused across queries.
    thread_local std::vector<std::pair<double, int>> heap;
    heap.clear();
    const auto cmp = std::greater<std::pair<double, int>>();
    const auto push = [&](const std::pair<double, int>& e) {
      heap.push_back(e);
      std::push_heap(heap.begin(), heap.end(), cmp);
    };
    // The node to visit next: taken from the heap, or the nearer child of the last one when that
    // is the heap's minimum anyway (then the order is the same and two heap operations are saved).
    std::pair<double, int> next{node_lower_bound(arm, nodes[0].lo, nodes[0].hi, kInf, false), 0};
    bool have_next = true;
    int expanded = 0;
    while (running()) {
      if (!have_next) {
        if (heap.empty()) break;
        std::pop_heap(heap.begin(), heap.end(), cmp);
        next = heap.back();
        heap.pop_back();
      }
      have_next = false;
      const auto [lb, ni] = next;
      if (lb >= best.clearance) break;
      const ObjectBVH::Node& node = nodes[ni];
      if (!node.leaf()) {
        // The sub-arc spheres tighten the node bounds only once the search has expanded
        // kSpheresAfterNodes nodes. A typical query expands about 50 (teapot), and there the
        // spheres' tests cost more time than the nodes they pruned (teapot distance median
        // 9.9 → 9.3 µs, 69k bunny 15.5 → 14.4 µs); a query past that is among many near nodes,
        // where they pay (without them at all, sphere-10⁶ means rose 36 %).
        const bool spheres = ++expanded > kSpheresAfterNodes;
        const auto bound = [&](int child) {
          return std::pair<double, int>{
              node_lower_bound(arm, nodes[child].lo, nodes[child].hi, best.clearance, spheres), child};
        };
        std::pair<double, int> near = bound(node.first), far = bound(node.first + 1);
        if (far < near) std::swap(near, far);
        if (far.first < best.clearance) push(far);
        if (near.first < best.clearance) {
          if (heap.empty() || near < heap.front()) {
            next = near, have_next = true;
          } else {
            push(near);
          }
        }
        continue;
      }
      for (int k = node.first; k < node.first + node.count && running(); ++k) {
        const Tri t = tree_tri(bvh, k);
        for (int si = 0; si < nsec; ++si) {
          const auto& s = arm.sections[si];
          const double reach = best.clearance + s.w;  // backbone distances ≥ reach cannot improve
          if (squared_distance_box_box(t.lo, t.hi, s.backbone_box.min(), s.backbone_box.max()) >= reach * reach)
            continue;
          section_clearance(arm, si, t, eps, true, best);
        }
      }
    }
  }

  return best;
}

}  // namespace detail

namespace detail {

ArmMeshDistance distance_search(const PreparedArm& arm, const ExactObject& object, const QueryOptions& options,
                                int seed_triangle) {
  ArmMeshDistance out;
  // Containment first: it is cheap (a ray, or nothing when p_0 is outside the object's box) and
  // spares the surface search, which would only find the nearest face from inside.
  if (inside_closed(arm, object, options)) {
    out.collision = true;
    out.distance = 0;
    out.section = 0;
    out.on_arm = out.on_object = arm.base_point;
    return out;
  }
  const double eps = contact_tolerance(arm, object);
  const Best best = surface_search(arm, object, options, kInf, false, seed_triangle);
  if (best.clearance <= eps) {
    out.collision = true;
    out.distance = 0;
    out.section = best.section, out.triangle = best.triangle;
    out.on_arm = out.on_object = best.on_object;
    return out;
  }
  out.distance = best.clearance;
  out.section = best.section, out.triangle = best.triangle;
  out.on_arm = best.on_arm, out.on_object = best.on_object;
  return out;
}

}  // namespace detail

ArmMeshDistance distance(const PreparedArm& arm, const ExactObject& object, const QueryOptions& options) {
  return detail::distance_search(arm, object, options, -1);
}

ArmMeshDistance distance(const Arm& arm, CapModel caps, const ExactObject& object, const QueryOptions& options) {
  thread_local PreparedArm prepared;
  prepare_arm(arm, caps, prepared);
  return distance(prepared, object, options);
}

}  // namespace cdecom
