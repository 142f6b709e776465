#pragma once
// Distance between a segment and a closed triangle, used as the capsule lower bound of a sub-arc
// piece (the arc lies within its sagitta of its chord, design note §4.5 "split further for the
// bounding volumes only"). Exact up to rounding: 0 if the segment meets the triangle, else the
// minimum over the endpoints against T and the segment against T's three edges.
#include "cdecom/mesh/triangle_axes.h"
#include "cdecom/types.h"

namespace cdecom {

// Distance from p to the segment [a, b] (degenerate-safe).
double distance_point_segment(const Vec3& p, const Vec3& a, const Vec3& b);

// Distance between segments [p0, p1] and [q0, q1] (Ericson RTCD §5.1.9, degenerate-safe).
double distance_segment_segment(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1);

double distance_segment_triangle(const Vec3& p0, const Vec3& p1, const Vec3& a, const Vec3& b, const Vec3& c);

// The same value (to rounding) for the triangle v[0..2] with its axes and the end heights
// h0 = n·(p0 − v0), h1 = n·(p1 − v0) at hand, cheaper when the segment stays on one side of the
// plane: an end's distance to T is its height when it lies inside every edge line, else its distance
// to the nearest edge it lies outside of; and an edge whose line has both ends strictly inside is
// never nearest to an inner point of the segment (its normal cone points the other way), so its
// segment–segment distance is skipped. Crossing segments and zero-area triangles take the routine above.
double distance_segment_triangle(const Vec3& p0, const Vec3& p1, const Vec3* v, const TriangleAxes& axes, double h0,
                                 double h1);

}  // namespace cdecom
