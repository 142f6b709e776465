// The circle of a section's backbone (a culling bound beside design note §4.5's spheres).
#include "cdecom/bvh/arc_circle.h"

namespace cdecom {

ArcCircle section_circle(const SubArc& arc) {
  ArcCircle c;
  const double size = arc.B0.cwiseAbs().maxCoeff() + arc.count * arc.len;
  if (!(std::abs(arc.kappa) * size >= 1e-6)) return c;  // also κ = 0 and NaN
  c.radius = 1 / std::abs(arc.kappa);
  c.centre = arc.B0 - arc.f0.linear().col(0) / arc.kappa;
  c.axis = arc.f0.linear().col(1);
  // The frame's columns are unit and orthogonal to ~u, the centre is off by ~u·(|B0| + R), and the
  // sub-arcs' Bézier backbones are off the ideal circle by ~u·(|B0| + s): 10⁻¹² of their sum bounds
  // all of it by orders of magnitude, and costs nothing against clearances of micrometres and up.
  c.slack = 1e-12 * (c.radius + c.centre.cwiseAbs().maxCoeff() + size);
  c.valid = true;
  return c;
}

ArcCircle circle_about(const Vec3& centre, const Vec3& axis, double r) {
  ArcCircle c;
  c.centre = centre, c.axis = axis, c.radius = r;
  c.slack = 1e-12 * (r + centre.cwiseAbs().maxCoeff());
  c.valid = r > 0;
  return c;
}

}  // namespace cdecom
