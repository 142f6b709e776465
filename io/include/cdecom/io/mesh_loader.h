#pragma once
// Loading object meshes, validated: OBJ, OFF, PLY and ASCII STL through cdecom's own
// double-precision readers (mesh_reader_double.h), every other format (binary STL, Collada, glTF,
// 3DS, ...) through assimp.
//
// Policy, stated once: polygons are triangulated by assimp (ear clipping, correct for non-convex
// faces); each mesh of the file is taken once in its own coordinates — node transforms and
// instancing are NOT applied (a Collada file with several instances of one geometry gives that
// geometry once); vertices with identical coordinates are welded; zero-area triangles are dropped
// and counted (they carry no geometry and give NaN normals); the pose is applied last, in double.
//
// Precision (issue 16): a decimal coordinate in OBJ, OFF, ASCII PLY or ASCII STL is read as the
// nearest double, and binary PLY as stored (float or double), so the exact answers are for the
// mesh the user gave. Debian's assimp stores coordinates as 32-bit floats (ai_real = float): files
// it reads are rounded to float (relative error ≤ 6e-8); binary STL is float32 by definition.
// LoadedMesh::reader and ::precision say which applied.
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
  std::string reader;                 // "cdecom obj", "cdecom ply (binary little-endian)", "assimp", ...
  std::string precision;              // how the coordinates were read, e.g. "float32 (assimp)"
  MeshTopology topology;
};

// Throws InputError ("PATH: rule") for a missing, empty, unreadable or malformed file, a file with
// no triangles, a non-finite coordinate, or an invalid pose. Never returns an empty mesh.
LoadedMesh load_mesh(const std::string& path, const MeshPose& pose = {});

}  // namespace cdecom
