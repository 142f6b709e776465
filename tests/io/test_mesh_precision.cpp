// Issue 16: coordinates reach the exact method in double. One triangle 1e-9 m inside or outside a
// straight section, written in every text format and as binary PLY (double), gives the analytic
// verdict and distance; a float-rounded load would not (float spacing at 0.045 m is 3.7e-9 m).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>

#include "cdecom/io/mesh_loader.h"
#include "cdecom/io/mesh_reader_double.h"
#include "cdecom/query/arm_mesh.h"
#include "test_helpers.h"

using namespace cdecom;
using cdecom::testing::expect_input_error;
using cdecom::testing::write_file;

namespace {

constexpr double kW = 0.045;  // tube radius; 0.045 and 0.045 ± 1e-9 are not floats

// The triangle in the plane x = x0, parallel to the straight section along z ∈ [0, 1]: its nearest
// point to the backbone is on the tube's side, so the distance is x0 − w with either cap model.
std::vector<Vec3> triangle_at(double x0) { return {{x0, -0.3, 0.2}, {x0, 0.3, 0.2}, {x0, 0.0, 0.8}}; }

std::string num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}
std::string xyz(const Vec3& p) { return num(p.x()) + " " + num(p.y()) + " " + num(p.z()); }

std::string as_obj(const std::vector<Vec3>& t) { return "v " + xyz(t[0]) + "\nv " + xyz(t[1]) + "\nv " + xyz(t[2]) + "\nf 1 2 3\n"; }
std::string as_off(const std::vector<Vec3>& t) { return "OFF\n3 1 0\n" + xyz(t[0]) + "\n" + xyz(t[1]) + "\n" + xyz(t[2]) + "\n3 0 1 2\n"; }
std::string as_stl(const std::vector<Vec3>& t) {
  return "solid tri\n facet normal 1 0 0\n  outer loop\n   vertex " + xyz(t[0]) + "\n   vertex " + xyz(t[1]) +
         "\n   vertex " + xyz(t[2]) + "\n  endloop\n endfacet\nendsolid tri\n";
}
std::string as_ascii_ply(const std::vector<Vec3>& t) {  // 'float' properties, %.17g text
  return "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
         "element face 1\nproperty list uchar int vertex_indices\nend_header\n" +
         xyz(t[0]) + "\n" + xyz(t[1]) + "\n" + xyz(t[2]) + "\n3 0 1 2\n";
}
void put(std::string& s, const void* p, std::size_t n, bool big) {
  const auto* b = static_cast<const unsigned char*>(p);
  const std::uint16_t one = 1;
  unsigned char first;
  std::memcpy(&first, &one, 1);
  const bool host_little = first == 1;
  for (std::size_t i = 0; i < n; ++i) s += static_cast<char>(b[(host_little == !big) ? i : n - 1 - i]);
}
std::string as_binary_ply(const std::vector<Vec3>& t, bool big, bool dbl) {
  std::string s = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                  " 1.0\ncomment made by test_mesh_precision\nelement vertex 3\n";
  for (const char* c : {"x", "y", "z"}) s += std::string("property ") + (dbl ? "double " : "float ") + c + "\n";
  s += "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  for (const Vec3& p : t)
    for (int k = 0; k < 3; ++k) {
      if (dbl) {
        const double v = p[k];
        put(s, &v, 8, big);
      } else {
        const float v = static_cast<float>(p[k]);
        put(s, &v, 4, big);
      }
    }
  s += '\3';
  for (std::int32_t i : {0, 1, 2}) put(s, &i, 4, big);
  return s;
}

Arm straight_section() {
  Arm arm;
  arm.sections.push_back({0.0, 1.0, 0.0, kW});
  return arm;
}

struct Format {
  const char* ext;
  std::function<std::string(const std::vector<Vec3>&)> write;
  const char* reader;
};

const std::vector<Format>& formats() {
  static const std::vector<Format> f = {
      {"obj", as_obj, "cdecom obj"},
      {"off", as_off, "cdecom off"},
      {"stl", as_stl, "cdecom stl (ascii)"},
      {"ply", as_ascii_ply, "cdecom ply (ascii)"},
      {"ply", [](const std::vector<Vec3>& t) { return as_binary_ply(t, false, true); }, "cdecom ply (binary little-endian)"},
      {"ply", [](const std::vector<Vec3>& t) { return as_binary_ply(t, true, true); }, "cdecom ply (binary big-endian)"},
  };
  return f;
}

}  // namespace

TEST(MeshPrecision, TriangleOneNanometreFromTheTubeInEveryFormat) {
  int file = 0;
  for (const Format& f : formats())
    for (const double delta : {1e-9, -1e-9}) {
      const std::vector<Vec3> tri = triangle_at(kW + delta);
      const std::string path = write_file("nm-" + std::to_string(file++) + "." + f.ext, f.write(tri));
      const LoadedMesh m = load_mesh(path);
      EXPECT_EQ(m.reader, f.reader) << path;
      ASSERT_EQ(m.mesh.vertices.size(), 3u) << path;
      for (const Vec3& v : m.mesh.vertices) EXPECT_EQ(v.x(), kW + delta) << path << ": not the file's double";
      const ExactObject object = prepare_object(m.mesh);
      for (const CapModel caps : {CapModel::flat, CapModel::round}) {
        const ArmMeshDistance d = distance(straight_section(), caps, object);
        EXPECT_EQ(collide(straight_section(), caps, object), delta < 0) << path << " " << to_string(caps);
        EXPECT_EQ(d.collision, delta < 0) << path;
        EXPECT_NEAR(d.distance, std::max(delta, 0.0), 1e-12) << path << " " << to_string(caps);
      }
    }
}

TEST(MeshPrecision, AsciiPlyFloatPropertiesAreReadAsTheirText) {
  // 0.1 is not a float: the text says 0.1, so the double nearest 0.1 it is, not float(0.1).
  const std::string path = write_file("float-text.ply", as_ascii_ply({{0.1, 0, 0}, {1, 0.2, 0}, {0, 0.3, 1}}));
  const LoadedMesh m = load_mesh(path);
  EXPECT_EQ(m.precision, "double (decimal text, correctly rounded)");
  bool found = false;
  for (const Vec3& v : m.mesh.vertices) found = found || v.x() == 0.1;
  EXPECT_TRUE(found);
  for (const Vec3& v : m.mesh.vertices) EXPECT_NE(v.x(), static_cast<double>(0.1f));
}

TEST(MeshPrecision, BinaryPlyFloatIsTheStoredFloatAndBinaryStlStaysWithAssimp) {
  const std::vector<Vec3> tri = triangle_at(kW + 1e-9);
  const LoadedMesh m = load_mesh(write_file("tri-f32.ply", as_binary_ply(tri, false, false)));
  EXPECT_EQ(m.precision, "float32 as stored (the file's own precision)");
  for (const Vec3& v : m.mesh.vertices) EXPECT_EQ(v.x(), static_cast<double>(static_cast<float>(kW + 1e-9)));

  std::string stl(80, ' ');
  const std::uint32_t n = 1;
  put(stl, &n, 4, false);
  const float data[12] = {1, 0, 0, 0.5f, 0, 0, 0.5f, 1, 0, 0.5f, 0, 1};
  for (float v : data) put(stl, &v, 4, false);
  stl += std::string(2, '\0');
  const LoadedMesh b = load_mesh(write_file("tri-binary.stl", stl));
  EXPECT_EQ(b.reader, "assimp");
  EXPECT_EQ(b.mesh.triangles.size(), 1u);
  // ASCII after a long run of leading spaces (more than the 84 bytes the binary rule looks at).
  const std::string padded = std::string(124, ' ') + "solid t\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n"
                             "   vertex 1 0 0\n   vertex 0 1 0\n  endloop\n endfacet\nendsolid t\n";
  const LoadedMesh sp = load_mesh(write_file("tri-spaces.stl", padded));
  EXPECT_EQ(sp.reader, "cdecom stl (ascii)");
  EXPECT_EQ(sp.mesh.triangles.size(), 1u);
  // "solid" at the start of a binary STL's header does not make it ASCII: the size decides.
  stl.replace(0, 5, "solid");
  EXPECT_EQ(load_mesh(write_file("tri-binary-solid.stl", stl)).reader, "assimp");
}

TEST(MeshPrecision, BadDoubleReaderInputNamesTheLineAndRule) {
  expect_input_error([] { load_mesh(write_file("short.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n")); },
                     {"short.off", "ends after 2 of 3 vertices"});
  expect_input_error([] { load_mesh(write_file("badface.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n")); },
                     {"badface.off", "line 6", "not an index in [0, 3)"});
  expect_input_error([] { load_mesh(write_file("word.obj", "v 0 0 0\nv 1 zero 0\nv 0 1 0\nf 1 2 3\n")); },
                     {"word.obj", "line 2", "'zero' is not a number"});
  expect_input_error([] { load_mesh(write_file("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n")); },
                     {"zero.obj", "line 4", "OBJ counts from 1"});
  expect_input_error([] { load_mesh(write_file("tri.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\n")); },
                     {"tri.stl", "line 6", "at least 3 vertices (got 2)"});
  expect_input_error([] { load_mesh(write_file("junk.stl", "solid x\nfacet normal 0 0 1\nbanana\n")); },
                     {"junk.stl", "line 3", "unexpected 'banana'"});
  // Neither ASCII nor binary by size: our error, never assimp's ASCII reader (which leaks on
  // malformed input: fuzz_mesh_stl's finding was 124 spaces, then a broken solid).
  expect_input_error([] { load_mesh(write_file("neither.stl", std::string(90, 'x'))); },
                     {"neither.stl", "line 1", "an ASCII STL starts with 'solid'", "84 + 50n bytes", "90 bytes"});
  expect_input_error([] { load_mesh(write_file("spaces.stl", std::string(124, ' ') + "solid bi \n outer loop\n")); },
                     {"spaces.stl", "line 3", "the file ends inside a facet"});
  std::string ply = as_binary_ply(triangle_at(0.5), false, true);
  ply.resize(ply.size() - 6);  // cut inside the face's indices
  expect_input_error([&] { load_mesh(write_file("cut.ply", ply)); }, {"cut.ply", "binary body ends inside element 'face' 0"});
  expect_input_error(
      [] {
        load_mesh(write_file("noz.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n0 0\n"));
      },
      {"noz.ply", "x, y and z"});
  // A declared count beyond long long (found by fuzz_mesh_off: the message's integer cast was undefined).
  expect_input_error([] { load_mesh(write_file("huge-count.off", "OFF\n6e107 1 0\n0 0 0\n")); },
                     {"huge-count.off", "header declares 6e+107 elements"});
  expect_input_error([] { load_mesh(write_file("fmt.ply", "ply\nelement vertex 0\nend_header\n")); }, {"fmt.ply", "no 'format'"});
}

TEST(MeshPrecision, OffKeywordVariantsAndCommentsAreRead) {
  const LoadedMesh m = load_mesh(write_file(
      "coff.off", "# made by hand\nCOFF 4 2 0\n0 0 0 255 0 0 255\n1 0 0 255 0 0 255\n1 1 0 0 0 0 255\n0 1 0 0 0 0 255\n"
                  "3 0 1 2 1 0 0\n3 0 2 3   # the second triangle\n"));
  EXPECT_EQ(m.mesh.triangles.size(), 2u);
  EXPECT_EQ(m.reader, "cdecom off");
}
