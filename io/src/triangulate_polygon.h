#pragma once
// Triangulating one polygon of a polygon soup by ear clipping in its best-fit plane, in double
// (assimp does the same in float; a non-convex face must be covered by triangles inside itself).
#include <array>
#include <vector>

#include "cdecom/types.h"

namespace cdecom {

// Appends triangles (indices into points) covering `polygon` with its winding. A polygon with no
// area or no ear left (self-intersecting) is fanned from its first vertex: its triangles are then
// zero-area or overlapping, as the file says, and load_mesh drops the zero-area ones.
void triangulate_polygon(const std::vector<Vec3>& points, const std::vector<int>& polygon,
                         std::vector<std::array<int, 3>>& out);

}  // namespace cdecom
