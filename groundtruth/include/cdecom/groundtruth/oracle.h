#pragma once
// The dense ground-truth oracle (design note §5): certifies, per arm configuration, whether the arm
// solid (flat or round caps) meets a triangle-mesh object, with a certified bracket on the
// separation. Built on CGAL AABB trees, which never appear in this header; validation only.
//
// Certificate. g(σ) = dist(P(σ), M) is 1-Lipschitz in arc length (chord ≤ arc), so for a backbone
// piece [a, b] every value lies above (g(a) + g(b) − (b − a))/2, and every sampled value is attained.
// Round: clearance c = min_i (dist(Γ_i, M) − w_i). Flat (§2 (I1), §4.4 "flat clearance"):
// c = min( min_{i,j} (dist(Γ_ij, M ∩ W_ij) − w_i), min_i dist(M, end discs of i) ); the disc terms
// are bracketed by a 2-D branch and bound over square cells (a cell's disc part lies in a ball about
// a disc point). Best-first bisection narrows [lo, hi] on c; the separation is max(0, c).
#include <cstddef>
#include <memory>

#include "cdecom/arm.h"
#include "cdecom/mesh/triangle_mesh.h"

namespace cdecom {

enum class Verdict { collide, free, unresolved };
const char* to_string(Verdict v);

struct OracleOptions {
  double h = 1e-2;               // initial backbone spacing, relative to the scene scale L
  double h_min = 1e-9;           // smallest piece (relative to L); pieces below it stop splitting
  double tolerance_abs = 1e-9;   // refine until hi − lo ≤ tolerance_abs·L + tolerance_rel·hi
  double tolerance_rel = 1e-6;
  bool decision_only = false;    // stop as soon as the verdict is certain (bracket may be wide)
  bool stop_at_collision = true; // a certain collision ends the search (separation is then 0)
  std::size_t max_samples = 100000;  // distance queries per configuration; then UNRESOLVED if undecided
};

struct OracleResult {
  Verdict verdict = Verdict::unresolved;
  double lo = 0, hi = 0;                    // certified bracket of the separation (≥ 0)
  double clearance_lo = 0, clearance_hi = 0; // certified bracket of the signed clearance c above
  bool contained = false;                   // closed object and p_0 strictly inside (§5)
  std::size_t samples = 0;                  // distance queries spent
};

class Oracle {
 public:
  // The object in world coordinates. Containment counts when `closed` (pass analyze_topology's
  // answer); then CGAL must also find it closed and free of self-intersections, else
  // std::invalid_argument, since containment would be undefined.
  Oracle(const TriangleMesh& object, bool closed);
  ~Oracle();
  Oracle(const Oracle&) = delete;
  Oracle& operator=(const Oracle&) = delete;

  // Thread-safe; validates the arm (InputError). Deterministic: same input, same result.
  OracleResult evaluate(const Arm& arm, CapModel caps, const OracleOptions& options = {}) const;

  bool closed() const;
  double object_scale() const;  // max |coordinate| of the object, its part of L
  std::size_t triangles() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cdecom
