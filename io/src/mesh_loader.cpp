#include "cdecom/io/mesh_loader.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "cdecom/error.h"

namespace cdecom {

void MeshPose::validate() const {
  if (!std::isfinite(scale) || !(scale > 0))
    throw InputError("--scale: must be a finite number > 0 (got " + std::to_string(scale) + ")");
  if (!rpy.allFinite()) throw InputError("--rotate-rpy: roll, pitch and yaw must be finite");
  if (!translation.allFinite()) throw InputError("--translate: x, y and z must be finite");
}

Vec3 MeshPose::apply(const Vec3& p) const {
  const Mat3 R = (Eigen::AngleAxisd(rpy.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy.y(), Vec3::UnitY()) *
                  Eigen::AngleAxisd(rpy.x(), Vec3::UnitX()))
                     .toRotationMatrix();
  return R * (scale * p) + translation;
}

namespace {

struct LexLess {
  bool operator()(const Vec3& a, const Vec3& b) const {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  }
};

// Zero area up to rounding: |cross| below 64u times the squared longest edge (the kernel's own
// degeneracy threshold, design note §4.3), so exactly collapsed edges are always caught.
bool zero_area(const Vec3& a, const Vec3& b, const Vec3& c) {
  const double u = std::numeric_limits<double>::epsilon() / 2;
  const double longest2 = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
  return (b - a).cross(c - a).norm() <= 64 * u * longest2;
}

// assimp silently skips an OBJ face line with fewer than three vertices; such a file is malformed
// (points are 'p' and lines 'l' in OBJ), so it is rejected with its line number instead.
void check_obj_faces(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  for (std::size_t no = 1; std::getline(in, line); ++no) {
    std::istringstream ss(line);
    std::string tag, ref;
    if (!(ss >> tag) || tag != "f") continue;
    int refs = 0;
    while (ss >> ref) ++refs;
    if (refs < 3)
      throw InputError(path + ": line " + std::to_string(no) + ": a face ('f') needs at least 3 vertices (got " +
                       std::to_string(refs) + ")");
  }
}

// OFF and PLY headers declare element counts that assimp reserves memory for before reading them
// (assimp-testmodels' OutOfMemory.off makes it take 16 GB). Every element needs at least one byte
// of the file, so a count beyond the file size is rejected up front.
void check_declared_counts(const std::string& path, bool ply) {
  const auto size = static_cast<double>(std::filesystem::file_size(path));
  std::ifstream in(path);
  std::string line;
  double declared = 0;
  std::size_t no = 0;
  while (std::getline(in, line) && no < 200) {
    ++no;
    std::istringstream ss(line);
    std::string word;
    if (!(ss >> word)) continue;
    if (ply) {
      std::string name;
      double count = 0;
      if (word == "end_header") break;
      if (word == "element" && ss >> name >> count) declared += count;
    } else {
      if (word[0] == '#' || word.find("OFF") != std::string::npos) continue;
      declared = std::atof(word.c_str());  // the vertex count: first number after the OFF keyword
      double faces = 0;
      if (ss >> faces) declared += faces;
      break;
    }
  }
  if (declared > size)
    throw InputError(path + ": line " + std::to_string(no) + ": header declares " + std::to_string(static_cast<long long>(declared)) +
                     " elements but the file has only " + std::to_string(static_cast<long long>(size)) + " bytes");
}

bool has_extension(const std::string& path, const std::string& ext) {
  std::string e = std::filesystem::path(path).extension().string();
  for (char& ch : e) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return e == ext;
}

}  // namespace

LoadedMesh load_mesh(const std::string& path, const MeshPose& pose) {
  pose.validate();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path + ": no such file");
  if (std::filesystem::file_size(path, ec) == 0) throw InputError(path + ": file is empty");
  if (!std::ifstream(path).good()) throw InputError(path + ": cannot be opened for reading");

  if (has_extension(path, ".obj")) check_obj_faces(path);
  if (has_extension(path, ".off")) check_declared_counts(path, false);
  if (has_extension(path, ".ply")) check_declared_counts(path, true);

  Assimp::Importer importer;
  // Only point/line primitives are sorted out; no step that silently drops or merges faces.
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_ValidateDataStructure);
  if (scene == nullptr) {
    std::string why = importer.GetErrorString();
    if (why.empty()) why = "unknown reason";
    throw InputError(path + ": cannot read mesh: " + why);
  }
  if ((scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0 || scene->mNumMeshes == 0)
    throw InputError(path + ": contains no mesh (file is empty or holds no geometry)");

  LoadedMesh out;
  out.path = path;
  out.source_meshes = scene->mNumMeshes;
  std::map<Vec3, int, LexLess> weld;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    std::vector<int> id(mesh->mNumVertices);
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& q = mesh->mVertices[v];
      const Vec3 p(q.x, q.y, q.z);
      if (!p.allFinite()) {
        std::ostringstream msg;
        msg << path << ": mesh " << m << ", vertex " << v << " (numbered as loaded): coordinates must be finite (got " << q.x << ", "
            << q.y << ", " << q.z << ")";
        throw InputError(msg.str());
      }
      const Vec3 posed = pose.apply(p);
      id[v] = weld.emplace(posed, static_cast<int>(weld.size())).first->second;
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices < 3) {
        ++out.non_triangles_ignored;
        continue;
      }
      ++out.triangles_read;  // aiProcess_Triangulate leaves only triangles of 3 indices
      out.mesh.triangles.push_back({id[face.mIndices[0]], id[face.mIndices[1]], id[face.mIndices[2]]});
    }
  }
  out.mesh.vertices.resize(weld.size());
  for (const auto& [p, i] : weld) out.mesh.vertices[i] = p;

  // Drop zero-area triangles, judged on the file's own coordinates scaled by the pose (rigid
  // motions do not change areas); this is where the teapot's 32 collapsed triangles go.
  std::vector<std::array<int, 3>> kept;
  kept.reserve(out.mesh.triangles.size());
  for (const auto& t : out.mesh.triangles) {
    if (zero_area(out.mesh.vertices[t[0]], out.mesh.vertices[t[1]], out.mesh.vertices[t[2]]))
      ++out.degenerate_dropped;
    else
      kept.push_back(t);
  }
  out.mesh.triangles.swap(kept);
  if (out.triangles_read == 0) throw InputError(path + ": contains no triangles (only points or lines)");
  if (out.mesh.triangles.empty())
    throw InputError(path + ": all " + std::to_string(out.triangles_read) + " triangles have zero area");

  // Keep only referenced vertices, so bounds and byte counts describe the surface itself.
  std::vector<int> remap(out.mesh.vertices.size(), -1);
  std::vector<Vec3> used;
  for (auto& t : out.mesh.triangles)
    for (int& i : t) {
      if (remap[i] < 0) {
        remap[i] = static_cast<int>(used.size());
        used.push_back(out.mesh.vertices[i]);
      }
      i = remap[i];
    }
  out.mesh.vertices.swap(used);
  out.topology = analyze_topology(out.mesh);
  return out;
}

}  // namespace cdecom
