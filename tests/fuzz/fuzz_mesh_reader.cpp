// The mesh loader through one reader per binary: CDECOM_FUZZ_EXT (".obj", ".off", ".ply", ".stl")
// picks the reader exactly as load_mesh does from a file name (binary STL goes to assimp).
// Every input must load or raise InputError; a loaded mesh must be non-empty and finite.
#include "cdecom/io/mesh_loader.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = cdecom::fuzz::write_scratch(std::string("mesh") + CDECOM_FUZZ_EXT, data, size);
  try {
    const cdecom::LoadedMesh m = cdecom::load_mesh(path);
    if (m.mesh.triangles.empty()) cdecom::fuzz::broken("load_mesh returned no triangles");
    for (const auto& t : m.mesh.triangles)
      for (int i : t)
        if (i < 0 || static_cast<std::size_t>(i) >= m.mesh.vertices.size()) cdecom::fuzz::broken("index out of range");
    for (const auto& v : m.mesh.vertices)
      if (!v.allFinite()) cdecom::fuzz::broken("non-finite vertex");
  } catch (const cdecom::InputError&) {
  }
  return 0;
}
