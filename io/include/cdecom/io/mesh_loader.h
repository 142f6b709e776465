#pragma once
// Loading object meshes through assimp (PLY, OBJ, STL, OFF, Collada, glTF, ...), validated.
//
// Policy, stated once: polygons are triangulated by assimp (ear clipping, correct for non-convex
// faces); each mesh of the file is taken once in its own coordinates — node transforms and
// instancing are NOT applied (a Collada file with several instances of one geometry gives that
// geometry once); vertices with identical coordinates are welded; zero-area triangles are dropped
// and counted (they carry no geometry and give NaN normals); the pose is applied last, in double.
//
// Precision: Debian's assimp stores coordinates as 32-bit floats (ai_real = float), so a file's
// coordinates are rounded to float on load (relative error ≤ 6e-8). Every exact answer is exact
// for the mesh as loaded; give coordinates that floats represent when a test needs them to the bit.
#include <cstddef>
#include <string>

#include "cdecom/mesh/topology.h"
#include "cdecom/mesh/triangle_mesh.h"
#include "cdecom/types.h"

namespace cdecom {

// Mesh pose: scale first, then roll-pitch-yaw about fixed x, y, z, then translate.
struct MeshPose {
  double scale = 1.0;
  Vec3 rpy = Vec3::Zero();
  Vec3 translation = Vec3::Zero();

  // Throws InputError unless every value is finite and scale > 0.
  void validate() const;
  // Applies the pose to one point.
  Vec3 apply(const Vec3& p) const;
};

struct LoadedMesh {
  TriangleMesh mesh;                  // posed, welded, zero-area triangles removed
  std::string path;
  std::size_t source_meshes = 0;      // meshes in the file (each taken once)
  std::size_t triangles_read = 0;     // triangles after triangulation, before dropping
  std::size_t degenerate_dropped = 0; // zero-area triangles removed
  std::size_t non_triangles_ignored = 0;  // point and line primitives (not surfaces)
  MeshTopology topology;
};

// Throws InputError ("PATH: rule") for a missing, empty, unreadable or malformed file, a file with
// no triangles, a non-finite coordinate, or an invalid pose. Never returns an empty mesh.
LoadedMesh load_mesh(const std::string& path, const MeshPose& pose = {});

}  // namespace cdecom
