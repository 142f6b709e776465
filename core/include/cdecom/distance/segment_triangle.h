#pragma once
// Distance between a segment and a closed triangle, used as the capsule lower bound of a sub-arc
// piece (the arc lies within its sagitta of its chord, design note §4.5 "split further for the
// bounding volumes only"). Exact up to rounding: 0 if the segment meets the triangle, else the
// minimum over the endpoints against T and the segment against T's three edges.
#include "cdecom/types.h"

namespace cdecom {

// Distance between segments [p0, p1] and [q0, q1] (Ericson RTCD §5.1.9, degenerate-safe).
double distance_segment_segment(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1);

double distance_segment_triangle(const Vec3& p0, const Vec3& p1, const Vec3& a, const Vec3& b, const Vec3& c);

}  // namespace cdecom
