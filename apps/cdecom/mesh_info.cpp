// cdecom mesh-info FILE [pose options]: what a new user checks before using a mesh.
#include <cstdio>
#include <iostream>

#include "cdecom/error.h"
#include "cdecom/io/mesh_loader.h"
#include "commands.h"
#include "options.h"

namespace cdecom::cli {

int mesh_info(int argc, char** argv) {
  const Options opts = parse_options(argc, argv, 2, {"--scale", "--translate", "--rotate-rpy"});
  if (opts.positional.size() != 1) throw InputError("mesh-info: expects exactly one mesh file (see --help)");
  const LoadedMesh m = load_mesh(opts.positional[0], parse_pose(opts));
  const Eigen::AlignedBox3d box = bounding_box(m.mesh);
  const Vec3 lo = box.min(), hi = box.max(), size = box.sizes();
  const MeshTopology& t = m.topology;
  std::printf("file:               %s\n", m.path.c_str());
  std::printf("reader:             %s\n", m.reader.c_str());
  std::printf("precision:          %s\n", m.precision.c_str());
  std::printf("meshes in file:     %zu (each taken once, node transforms not applied)\n", m.source_meshes);
  std::printf("triangles read:     %zu\n", m.triangles_read);
  std::printf("zero-area dropped:  %zu\n", m.degenerate_dropped);
  std::printf("triangles kept:     %zu\n", m.mesh.triangles.size());
  std::printf("vertices:           %zu\n", m.mesh.vertices.size());
  if (m.non_triangles_ignored) std::printf("points/lines ignored: %zu\n", m.non_triangles_ignored);
  if (t.closed())
    std::printf("closed:             yes (a solid: containment counts)\n");
  else
    std::printf("closed:             no (%zu boundary, %zu non-manifold, %zu misoriented edges)\n", t.boundary_edges,
                t.non_manifold_edges, t.misoriented_edges);
  std::printf("bounding box min:   %.9g %.9g %.9g\n", lo.x(), lo.y(), lo.z());
  std::printf("bounding box max:   %.9g %.9g %.9g\n", hi.x(), hi.y(), hi.z());
  std::printf("size:               %.9g %.9g %.9g\n", size.x(), size.y(), size.z());
  return 0;
}

}  // namespace cdecom::cli
