// Dense self-collision oracle: see self_oracle.h for the certificate.
#include "cdecom/groundtruth/self_oracle.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <vector>

#include "cdecom/distance/point_solid.h"
#include "cdecom/kinematics/forward.h"
#include "cdecom/kinematics/subarc.h"
#include "cdecom/io/random_configurations.h"
#include "cdecom/query/self_collision.h"

namespace cdecom {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.141592653589793238462643383279502884;

// Closest distance between segments [p0, p1] and [q0, q1] (clamped parametric minimisation with
// the degenerate cases handled; written for the oracle, not shared with the kernel).
double segment_segment(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1) {
  const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0, t = 0;
  if (a <= 0 && e <= 0) return r.norm();
  if (a <= 0) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= 0) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), den = a * e - b * b;
      s = den > 0 ? std::clamp((b * f - c * e) / den, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0, s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1, s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  // Also the four end-point candidates, which guards the near-parallel case against rounding.
  double best = (p0 + s * d1 - (q0 + t * d2)).norm();
  const auto pt_seg = [](const Vec3& p, const Vec3& a0, const Vec3& a1) {
    const Vec3 d = a1 - a0;
    const double l2 = d.squaredNorm();
    const double u = l2 > 0 ? std::clamp((p - a0).dot(d) / l2, 0.0, 1.0) : 0.0;
    return (p - a0 - u * d).norm();
  };
  best = std::min({best, pt_seg(p0, q0, q1), pt_seg(p1, q0, q1), pt_seg(q0, p0, p1), pt_seg(q1, p0, p1)});
  return best;
}

// Largest distance from an arc piece of length l (curvature k) to its chord: R(1 − cos(θ/2)),
// written as (l/2)·sin(θ/4)·sinc(θ/4), θ = |k|l ≤ π.
double sagitta(double k, double l) {
  const double q = 0.25 * std::abs(k) * l;
  const double sinc = q > 1e-8 ? std::sin(q) / q : 1.0;
  return 0.5 * l * std::sin(q) * sinc;
}

struct Sec {
  Frame F;
  double k, s, w;
};

struct Item {
  int i, j, piece;  // section pair and which counted rectangle
  double a, b, c, d;
  double lb;
  bool operator<(const Item& o) const { return lb > o.lb; }  // min-heap
};

}  // namespace

SelfOracleResult self_oracle(const Arm& arm, CapModel caps, const SelfOracleOptions& opt) {
  validate_arm(arm, caps);
  const ArmFrames frames = forward_kinematics(arm);
  const int n = static_cast<int>(arm.sections.size());
  std::vector<Sec> sec(n);
  double L = arm.base.translation().cwiseAbs().maxCoeff(), wmax = 0;
  for (int i = 0; i < n; ++i) {
    sec[i] = {frames.start[i], arm.sections[i].kappa, arm.sections[i].s, arm.sections[i].w};
    L += sec[i].s, wmax = std::max(wmax, sec[i].w);
  }
  L += wmax;
  const double eta = 1e-13 * L;
  const std::vector<SubArc> arcs = make_subarcs(arm, frames);
  std::vector<int> first(n + 1, 0);
  for (const SubArc& a : arcs) first[a.section + 1]++;
  for (int i = 0; i < n; ++i) first[i + 1] += first[i];

  SelfOracleResult res;
  double hi = kInf, round_hi = kInf;
  std::priority_queue<Item> heap;
  // Pieces of bend ≤ π/2 and length ≤ h·L to start with.
  auto initial = [&](double lo_, double hi_, double k) {
    double len = std::min(opt.h * L, k != 0 ? 0.5 * kPi / std::abs(k) : kInf);
    return std::max(1, static_cast<int>(std::ceil((hi_ - lo_) / len)));
  };
  // Counted rectangles of the rule (self_collision.h), restated.
  struct Rect {
    double a, b, c, d;
    bool whole_j;
  };
  auto rects = [&](int i, int j, std::vector<Rect>& out) {
    out.clear();
    if (j >= i + 2) {
      out.push_back({0, sec[i].s, 0, sec[j].s, true});
      return;
    }
    double ni, nj;
    if (caps == CapModel::round) {
      ni = nj = 2 * (sec[i].w + sec[j].w);
    } else {
      ni = std::abs(sec[i].k) * sec[i].s <= kPi ? sec[i].s : kPi / std::abs(sec[i].k);
      nj = std::abs(sec[j].k) * sec[j].s <= kPi ? sec[j].s : kPi / std::abs(sec[j].k);
    }
    ni = std::min(ni, sec[i].s), nj = std::min(nj, sec[j].s);
    if (ni < sec[i].s) out.push_back({0, sec[i].s - ni, 0, sec[j].s, true});
    if (nj < sec[j].s) out.push_back({sec[i].s - ni, sec[i].s, nj, sec[j].s, false});
  };
  auto P = [&](int i, double t) { return backbone_point(sec[i].F, sec[i].k, t); };
  auto bound = [&](Item& it) {
    const double W = sec[it.i].w + sec[it.j].w;
    it.lb = segment_segment(P(it.i, it.a), P(it.i, it.b), P(it.j, it.c), P(it.j, it.d)) -
            (1 + 1e-12) * (sagitta(sec[it.i].k, it.b - it.a) + sagitta(sec[it.j].k, it.d - it.c)) - W - eta;
  };
  std::vector<std::vector<Rect>> rect_of(n * n);
  auto sample = [&](const Item& it) {
    ++res.samples;
    const double sm = 0.5 * (it.a + it.b), tm = 0.5 * (it.c + it.d);
    const Vec3 p = P(it.i, sm), q = P(it.j, tm);
    const double W = sec[it.i].w + sec[it.j].w;
    round_hi = std::min(round_hi, (p - q).norm() - W + eta);
    if (caps == CapModel::round) {
      hi = round_hi;
      return;
    }
    // Flat: attained disc points.
    const Vec3 ta = backbone_tangent(sec[it.i].F, sec[it.i].k, sm), tb = backbone_tangent(sec[it.j].F, sec[it.j].k, tm);
    Vec3 va = (q - p) - (q - p).dot(ta) * ta, vb = (p - q) - (p - q).dot(tb) * tb;
    const Vec3 x = va.norm() > 0 ? Vec3(p + sec[it.i].w * va.normalized()) : p;
    const Vec3 y = vb.norm() > 0 ? Vec3(q + sec[it.j].w * vb.normalized()) : q;
    hi = std::min(hi, (x - y).norm() + eta);
    if (rect_of[it.i * n + it.j][it.piece].whole_j) {
      const double sd = signed_distance_point_section(x, &arcs[first[it.j]], first[it.j + 1] - first[it.j], caps);
      if (sd <= 0) hi = std::min(hi, 0.0);  // x lies in both solids: they meet
      else hi = std::min(hi, sd + eta);
    }
  };

  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      rects(i, j, rect_of[i * n + j]);
      const auto& rs = rect_of[i * n + j];
      for (int r = 0; r < static_cast<int>(rs.size()); ++r) {
        const int mi = initial(rs[r].a, rs[r].b, sec[i].k), mj = initial(rs[r].c, rs[r].d, sec[j].k);
        for (int u = 0; u < mi; ++u)
          for (int v = 0; v < mj; ++v) {
            Item it{i, j, r, rs[r].a + (rs[r].b - rs[r].a) * u / mi, rs[r].a + (rs[r].b - rs[r].a) * (u + 1) / mi,
                    rs[r].c + (rs[r].d - rs[r].c) * v / mj, rs[r].c + (rs[r].d - rs[r].c) * (v + 1) / mj, 0};
            bound(it);
            sample(it);
            heap.push(it);
          }
      }
    }
  if (heap.empty()) {
    res.verdict = Verdict::free;
    res.lo = res.hi = res.round_hi = kInf;
    return res;
  }
  std::size_t items = 0;
  while (!heap.empty()) {
    const Item top = heap.top();
    const double lo = top.lb;
    if (hi <= 0) break;  // a certain collision
    // Flat caps refine the round-capped bracket [lo, round_hi]: the flat upper bound need not meet
    // it (closest pair at a cap).
    const double top_hi = caps == CapModel::flat ? round_hi : hi;
    // Narrow enough, and the sign decided (near-contact sets sit closer to 0 than the tolerance).
    if (top_hi - lo <= opt.tolerance_abs * L + opt.tolerance_rel * std::abs(top_hi) && (lo > 0 || top_hi <= 0)) break;
    if (++items > opt.max_items) break;
    heap.pop();
    if (lo >= top_hi) continue;
    Item l = top, r = top;
    if (top.b - top.a >= top.d - top.c) {
      l.b = r.a = 0.5 * (top.a + top.b);
    } else {
      l.d = r.c = 0.5 * (top.c + top.d);
    }
    for (Item* x : {&l, &r}) {
      bound(*x);
      sample(*x);
      if (x->lb < (caps == CapModel::flat ? round_hi : hi)) heap.push(*x);
    }
  }
  res.hi = hi;
  res.round_hi = round_hi;
  res.lo = heap.empty() ? std::min(hi, round_hi) : std::min({hi, round_hi, heap.top().lb});
  if (res.hi <= 0) res.verdict = Verdict::collide;
  else if (res.lo > 0) res.verdict = Verdict::free;
  else res.verdict = Verdict::unresolved;
  return res;
}

std::vector<Arm> self_near_contact_configurations(const ArmDescription& arm, CapModel caps, std::size_t count,
                                                  double band, std::uint64_t seed) {
  std::vector<Arm> free_side, hit_side;
  const std::size_t want_free = (count + 1) / 2, want_hit = count / 2;
  auto scaled = [](const Arm& a, double t) {
    Arm b = a;
    for (auto& s : b.sections) s.kappa *= t;
    return b;
  };
  for (std::uint64_t k = 0; k < 200 * count + 1000; ++k) {
    if (free_side.size() >= want_free && hit_side.size() >= want_hit) break;
    const bool aim_free = k % 2 == 0;
    if (aim_free ? free_side.size() >= want_free : hit_side.size() >= want_hit) continue;
    const Arm c = random_configurations(arm, 1, seed * 0x9E3779B97F4A7C15ull + k)[0];
    if (!(self_distance(c, caps).clearance <= 0)) continue;
    double lo = 0, hi = 1;  // clearance(lo) > 0 ≥ clearance(hi)
    for (int it = 0; it < 80; ++it) {
      const double t = 0.5 * (lo + hi);
      const Arm a = scaled(c, t);
      const double cl = self_distance(a, caps).clearance;
      const bool ok = aim_free ? (cl >= band / 1000 && cl <= band) : (cl <= -band / 1000 && cl >= -band);
      if (ok) {
        (aim_free ? free_side : hit_side).push_back(a);
        break;
      }
      (cl > 0 ? lo : hi) = t;
    }
  }
  free_side.insert(free_side.end(), hit_side.begin(), hit_side.end());
  return free_side;
}

}  // namespace cdecom
