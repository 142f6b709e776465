// Elementary geometry the paper's steps rely on: faces and their planes Q_j, point/segment
// distances, and the paper's polar system about c_i (§II-C).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "cdecom/error.h"
#include "cdecom/kinematics/forward.h"
#include "paper_internal.h"

namespace cdecom::paper::detail {

namespace {
const double kPi = 3.14159265358979323846;
}  // namespace

double checked(double value, const char* step) {
  if (!std::isfinite(value)) {
    std::ostringstream msg;
    msg << "paper CD-ECoM port: " << step << " produced a non-finite value (" << value
        << "); the centre-based formulas cannot represent this configuration";
    throw InputError(msg.str());
  }
  return value;
}

Face make_face(const std::vector<Vec3>& vertices) {
  if (vertices.size() < 3) throw InputError("paper CD-ECoM port: a face needs at least 3 vertices");
  for (const Vec3& p : vertices)
    if (!p.allFinite()) throw InputError("paper CD-ECoM port: face vertex is not finite");
  Face f;
  f.v = vertices;
  // Newell normal: exact for planar polygons, the paper assumes planarity (#10).
  Vec3 n = Vec3::Zero();
  double diam2 = 0;
  std::size_t longest = 0;
  for (std::size_t k = 0; k < f.v.size(); ++k) {
    const Vec3& a = f.v[k];
    const Vec3& b = f.v[(k + 1) % f.v.size()];
    n += (a - f.v[0]).cross(b - f.v[0]);
    const double e2 = (b - a).squaredNorm();
    if (e2 > diam2) diam2 = e2, longest = k;
  }
  if (n.norm() > 1e-14 * diam2 && diam2 > 0) {
    f.n = n.normalized();
  } else {
    // Zero area: Q_j does not exist. Reading: any plane through the longest edge, with "q in f_j"
    // always false, so every later step falls back to the face's edges.
    f.degenerate = true;
    const Vec3 e = f.v[(longest + 1) % f.v.size()] - f.v[longest];
    Vec3 m = e.unitOrthogonal();
    if (!(e.squaredNorm() > 0)) m = Vec3::UnitZ();
    f.n = m;
  }
  return f;
}

bool Face::contains(const Vec3& q) const {
  if (degenerate) return false;
  bool pos = false, neg = false;
  for (std::size_t k = 0; k < v.size(); ++k) {
    const Vec3& a = v[k];
    const Vec3& b = v[(k + 1) % v.size()];
    const double side = n.dot((b - a).cross(q - a));
    if (side > 0) pos = true;
    if (side < 0) neg = true;
  }
  return !(pos && neg);
}

PointSegment point_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double dd = d.squaredNorm();
  double t = dd > 0 ? (p - a).dot(d) / dd : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const Vec3 q = a + t * d;
  return {(p - q).norm(), q};
}

SegmentSegment segment_segment(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1) {
  // Ericson, Real-Time Collision Detection §5.1.9, with a generous choice for parallel segments.
  const Vec3 d1 = a1 - a0, d2 = b1 - b0, r = a0 - b0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0, t = 0;
  if (a <= 0 && e <= 0) {
    s = t = 0;
  } else if (a <= 0) {
    s = 0;
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= 0) {
      t = 0;
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2);
      const double denom = a * e - b * b;
      if (denom <= 1e-14 * a * e) {
        // Parallel: the closest pairs are not unique. Take p in the middle of the overlap of b's
        // shadow on a when there is one (an interior p); else the nearer ends are the pair.
        const double u0 = (b0 - a0).dot(d1) / a, u1 = (b1 - a0).dot(d1) / a;
        const double lo = std::max(0.0, std::min(u0, u1)), hi = std::min(1.0, std::max(u0, u1));
        s = lo <= hi ? 0.5 * (lo + hi) : (std::max(u0, u1) < 0 ? 0.0 : 1.0);
        const Vec3 p = a0 + s * d1;
        const PointSegment ps = point_segment(p, b0, b1);
        return {ps.d, s, p, ps.q};
      }
      s = std::clamp((b * f - c * e) / denom, 0.0, 1.0);
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  const Vec3 p = a0 + s * d1, q = b0 + t * d2;
  return {(p - q).norm(), s, p, q};
}

CurvedSection::CurvedSection(const Frame& F, const Section& sec)
    : o(F.translation()),
      x(F.linear().col(0)),
      y(F.linear().col(1)),
      z(F.linear().col(2)),
      kappa(sec.kappa),
      s(sec.s),
      w(sec.w) {
  // §II-A: c_i lies on the x_i axis at -1/kappa (negative x for kappa > 0, positive for kappa < 0).
  r = checked(1.0 / std::abs(kappa), "centre radius r_i = 1/|kappa_i|");
  checked(r * r, "r_i^2 (|kappa_i| below about 1e-154)");  // Procedure 3 squares r_i
  c = o - x / kappa;
  for (int k = 0; k < 3; ++k) checked(c[k], "centre c_i = o_i - x_i/kappa_i");
  // Eq. (2) taken literally, with theta in [0, 2*pi): for kappa < 0 and |kappa| s > pi the lower
  // bound pi + s kappa is negative and that part of the arc is never "in range" (#12).
  if (kappa > 0) {
    theta_min = 0.0;
    theta_max = s * kappa;
  } else {
    theta_min = kPi + s * kappa;
    theta_max = kPi;
  }
  p0 = o;
  p1 = backbone_point(F, kappa, s);
  t0 = z;
  t1 = backbone_tangent(F, kappa, s);
}

double CurvedSection::rho(const Eigen::Vector2d& a) { return std::hypot(a.x(), a.y()); }

double CurvedSection::theta(const Eigen::Vector2d& a) {
  // Fig. 4: polar axis x_i; the branch [0, 2*pi) is the one in which eq. (2)'s bounds are
  // non-negative for |kappa| s <= pi (the paper names no branch; flaw #12 is measured with it).
  double th = std::atan2(a.y(), a.x());
  if (th < 0) th += 2.0 * kPi;
  return th;
}

bool CurvedSection::circle_point(const Eigen::Vector2d& a, Vec3* out) const {
  const double len = rho(a);
  if (!(len > 0)) return false;
  *out = from2d((r / len) * a);
  return true;
}

Vec3 CurvedSection::arc_midpoint() const {
  const double th = 0.5 * (theta_min + theta_max);
  return from2d({r * std::cos(th), r * std::sin(th)});
}

}  // namespace cdecom::paper::detail
