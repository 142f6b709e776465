#pragma once
// Squared distances from the centres of a sub-arc's piece spheres to a box (§4.5), two pieces at a
// time with SSE2 (the x86-64 baseline; a scalar loop elsewhere). Per axis max(lo − p, p − hi, 0)
// is the value of squared_distance_point_box's branches and the sum runs in its axis order: the same
// arithmetic, so the traversals keep their decisions; only the work per piece is halved.
#include "cdecom/bvh/object_bvh.h"
#include "cdecom/query/arm_mesh.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace cdecom::detail {

// d2[k] for every piece k whose pair {2i, 2i + 1} meets `among` (bit k: piece k); the rest unset.
inline void piece_box_squared_distances(const PreparedArm::PieceSpheres& p, const Vec3& lo, const Vec3& hi,
                                        unsigned among, double* d2) {
  constexpr int n = PreparedArm::kPiecesPerArc;
  static_assert(n % 2 == 0, "pieces are taken two at a time");
#if defined(__SSE2__)
  const __m128d zero = _mm_setzero_pd();
  const __m128d lx = _mm_set1_pd(lo.x()), ly = _mm_set1_pd(lo.y()), lz = _mm_set1_pd(lo.z());
  const __m128d hx = _mm_set1_pd(hi.x()), hy = _mm_set1_pd(hi.y()), hz = _mm_set1_pd(hi.z());
  for (int j = 0; j < n; j += 2) {
    if (!((among >> j) & 3u)) continue;
    const __m128d x = _mm_loadu_pd(p.x + j), y = _mm_loadu_pd(p.y + j), z = _mm_loadu_pd(p.z + j);
    const __m128d ex = _mm_max_pd(_mm_max_pd(_mm_sub_pd(lx, x), _mm_sub_pd(x, hx)), zero);
    const __m128d ey = _mm_max_pd(_mm_max_pd(_mm_sub_pd(ly, y), _mm_sub_pd(y, hy)), zero);
    const __m128d ez = _mm_max_pd(_mm_max_pd(_mm_sub_pd(lz, z), _mm_sub_pd(z, hz)), zero);
    _mm_storeu_pd(d2 + j, _mm_add_pd(_mm_add_pd(_mm_mul_pd(ex, ex), _mm_mul_pd(ey, ey)), _mm_mul_pd(ez, ez)));
  }
#else
  for (int k = 0; k < n; ++k)
    if ((among >> (k & ~1)) & 3u) d2[k] = squared_distance_point_box(Vec3(p.x[k], p.y[k], p.z[k]), lo, hi);
#endif
}

}  // namespace cdecom::detail
