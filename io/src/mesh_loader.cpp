#include "cdecom/io/mesh_loader.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "cdecom/error.h"
#include "cdecom/io/mesh_reader_double.h"
#include "triangulate_polygon.h"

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
  if (declared > size) {
    // %.15g, not a cast to an integer: a declared count beyond long long's range made the cast
    // undefined (found by fuzz_mesh_off and fuzz_mesh_ply under UBSan).
    char count[32];
    std::snprintf(count, sizeof count, "%.15g", declared);
    throw InputError(path + ": line " + std::to_string(no) + ": header declares " + count +
                     " elements but the file has only " + std::to_string(static_cast<long long>(size)) + " bytes");
  }
}

bool has_extension(const std::string& path, const std::string& ext) {
  std::string e = std::filesystem::path(path).extension().string();
  for (char& ch : e) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return e == ext;
}

}  // namespace

namespace {

// The file's points and triangles (file coordinates), from either reader.
struct Triangles {
  std::vector<Vec3> points;
  std::vector<std::array<int, 3>> triangles;
};

Triangles read_with_assimp(const std::string& path, LoadedMesh& out) {
  Assimp::Importer importer;
  // Only point/line primitives are sorted out; no step that silently drops or merges faces.
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_ValidateDataStructure);
  if (scene == nullptr) {
    std::string why = importer.GetErrorString();
    if (why.empty()) why = "unknown reason";
    throw InputError(path + ": cannot read mesh: " + why);
  }
  if ((scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0 || scene->mNumMeshes == 0)
    throw InputError(path + ": contains no mesh (file is empty or holds no geometry)");
  out.source_meshes = scene->mNumMeshes;
  out.reader = "assimp";
  out.precision = "float32 (assimp stores coordinates as 32-bit floats)";
  Triangles t;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[m];
    const int first = static_cast<int>(t.points.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& q = mesh->mVertices[v];
      const Vec3 p(q.x, q.y, q.z);
      if (!p.allFinite()) {
        std::ostringstream msg;
        msg << path << ": mesh " << m << ", vertex " << v << " (numbered as loaded): coordinates must be finite (got " << q.x << ", "
            << q.y << ", " << q.z << ")";
        throw InputError(msg.str());
      }
      t.points.push_back(p);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices < 3) {
        ++out.non_triangles_ignored;
        continue;
      }
      // aiProcess_Triangulate leaves only triangles of 3 indices
      t.triangles.push_back({first + static_cast<int>(face.mIndices[0]), first + static_cast<int>(face.mIndices[1]),
                             first + static_cast<int>(face.mIndices[2])});
    }
  }
  return t;
}

Triangles read_in_double(DoubleFormat format, const std::string& data, const std::string& path, LoadedMesh& out) {
  PolygonSoup soup = read_polygon_soup(format, data, path);
  out.source_meshes = soup.meshes;
  out.non_triangles_ignored = soup.points_or_lines;
  out.reader = soup.reader;
  out.precision = soup.precision;
  Triangles t;
  for (const auto& polygon : soup.polygons) triangulate_polygon(soup.points, polygon, t.triangles);
  t.points = std::move(soup.points);
  return t;
}

}  // namespace

LoadedMesh load_mesh(const std::string& path, const MeshPose& pose) {
  pose.validate();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw InputError(path + ": no such file");
  const auto size = std::filesystem::file_size(path, ec);
  if (size == 0) throw InputError(path + ": file is empty");
  std::ifstream in(path, std::ios::binary);
  if (!in.good()) throw InputError(path + ": cannot be opened for reading");

  if (has_extension(path, ".off")) check_declared_counts(path, false);
  if (has_extension(path, ".ply")) check_declared_counts(path, true);

  // OBJ, OFF, PLY and ASCII STL in double (mesh_reader_double.h says why), the rest by assimp.
  std::string head(84, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  const DoubleFormat format = double_format_for(path, head, static_cast<std::size_t>(size));

  LoadedMesh out;
  out.path = path;
  Triangles file;
  if (format != DoubleFormat::none) {
    std::string data = head;
    data.resize(static_cast<std::size_t>(size));
    in.read(data.data() + head.size(), static_cast<std::streamsize>(data.size() - head.size()));
    data.resize(head.size() + static_cast<std::size_t>(in.gcount()));
    file = read_in_double(format, data, path, out);
  } else {
    file = read_with_assimp(path, out);
  }
  out.triangles_read = file.triangles.size();

  // Pose in double, then weld identical posed coordinates.
  std::map<Vec3, int, LexLess> weld;
  std::vector<int> id(file.points.size());
  for (std::size_t v = 0; v < file.points.size(); ++v)
    id[v] = weld.emplace(pose.apply(file.points[v]), static_cast<int>(weld.size())).first->second;
  out.mesh.vertices.resize(weld.size());
  for (const auto& [p, i] : weld) out.mesh.vertices[i] = p;
  out.mesh.triangles.reserve(file.triangles.size());
  for (const auto& t : file.triangles) out.mesh.triangles.push_back({id[t[0]], id[t[1]], id[t[2]]});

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
