// Mesh loading through assimp: every supported format, triangulation of non-convex polygons,
// degenerate faces, closedness, the pose, and every validation rule with its message.
#include <assimp/Exporter.hpp>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cmath>
#include <filesystem>

#include "cdecom/io/mesh_loader.h"
#include "test_helpers.h"

using namespace cdecom;
using cdecom::testing::dataset;
using cdecom::testing::expect_input_error;
using cdecom::testing::write_file;

namespace {

// Unit cube [0,1]^3 with outward quads, in several text formats.
const char* kBoxObj =
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
    "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";

std::string box_ply() {
  return "ply\nformat ascii 1.0\nelement vertex 8\nproperty float x\nproperty float y\nproperty float z\n"
         "element face 6\nproperty list uchar int vertex_indices\nend_header\n"
         "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
         "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";
}

std::string box_off() {
  return "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
         "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";
}

std::string box_stl() {
  // The same 12 triangles, each with its own three vertices, as STL stores them.
  const int quads[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  const double v[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  std::string s = "solid box\n";
  auto tri = [&](int a, int b, int c) {
    s += " facet normal 0 0 0\n  outer loop\n";
    for (int i : {a, b, c})
      s += "   vertex " + std::to_string(v[i][0]) + " " + std::to_string(v[i][1]) + " " + std::to_string(v[i][2]) + "\n";
    s += "  endloop\n endfacet\n";
  };
  for (const auto& q : quads) {
    tri(q[0], q[1], q[2]);
    tri(q[0], q[2], q[3]);
  }
  return s + "endsolid box\n";
}

void expect_unit_box(const LoadedMesh& m) {
  EXPECT_EQ(m.triangles_read, 12u);
  EXPECT_EQ(m.degenerate_dropped, 0u);
  EXPECT_EQ(m.mesh.triangles.size(), 12u);
  EXPECT_EQ(m.mesh.vertices.size(), 8u);
  EXPECT_TRUE(m.topology.closed()) << m.path;
  const auto box = bounding_box(m.mesh);
  EXPECT_NEAR((box.min() - Vec3(0, 0, 0)).norm(), 0, 1e-6);
  EXPECT_NEAR((box.max() - Vec3(1, 1, 1)).norm(), 0, 1e-6);
  double area = 0;
  for (const auto& t : m.mesh.triangles)
    area += 0.5 * (m.mesh.vertices[t[1]] - m.mesh.vertices[t[0]]).cross(m.mesh.vertices[t[2]] - m.mesh.vertices[t[0]]).norm();
  EXPECT_NEAR(area, 6.0, 1e-6);
}

}  // namespace

TEST(MeshLoader, TextFormatsGiveTheSameClosedBox) {
  expect_unit_box(load_mesh(write_file("box.obj", kBoxObj)));
  expect_unit_box(load_mesh(write_file("box.ply", box_ply())));
  expect_unit_box(load_mesh(write_file("box.off", box_off())));
  expect_unit_box(load_mesh(write_file("box.stl", box_stl())));  // vertices welded by position
}

TEST(MeshLoader, ColladaAndGltfFromAssimpsExporter) {
  Assimp::Importer importer;
  const std::string obj = write_file("export-src.obj", kBoxObj);
  const aiScene* scene = importer.ReadFile(obj, aiProcess_Triangulate);
  ASSERT_NE(scene, nullptr);
  Assimp::Exporter exporter;
  const auto dir = cdecom::testing::scratch_dir();
  ASSERT_EQ(exporter.Export(scene, "collada", (dir / "box.dae").string()), AI_SUCCESS) << exporter.GetErrorString();
  ASSERT_EQ(exporter.Export(scene, "gltf2", (dir / "box.gltf").string()), AI_SUCCESS) << exporter.GetErrorString();
  ASSERT_EQ(exporter.Export(scene, "glb2", (dir / "box.glb").string()), AI_SUCCESS) << exporter.GetErrorString();
  expect_unit_box(load_mesh((dir / "box.dae").string()));
  expect_unit_box(load_mesh((dir / "box.gltf").string()));
  expect_unit_box(load_mesh((dir / "box.glb").string()));
}

TEST(MeshLoader, NonConvexPolygonIsTriangulatedInsideItself) {
  // U19's L-shaped hexagon (design note §6) as one OBJ face in the plane y = 0.05.
  const double xz[6][2] = {{-2, -1}, {-1.2, -1}, {-1.2, 1.2}, {1, 1.2}, {1, 2}, {-2, 2}};
  std::string obj;
  for (const auto& p : xz) obj += "v " + std::to_string(p[0]) + " 0.05 " + std::to_string(p[1]) + "\n";
  obj += "f 1 2 3 4 5 6\n";
  const LoadedMesh m = load_mesh(write_file("lhex.obj", obj));
  ASSERT_EQ(m.mesh.triangles.size(), 4u);
  const double polygon_area = 0.8 * 3.0 + 2.2 * 0.8;  // the vertical bar plus the top arm
  double area = 0;
  for (const auto& t : m.mesh.triangles) {
    const Vec3 a = m.mesh.vertices[t[0]], b = m.mesh.vertices[t[1]], c = m.mesh.vertices[t[2]];
    area += 0.5 * (b - a).cross(c - a).norm();
    // Every triangle lies inside the L: its centroid is not in the notch x > -1.2, z < 1.2.
    const Vec3 g = (a + b + c) / 3;
    EXPECT_FALSE(g.x() > -1.2 && g.z() < 1.2) << "triangle outside the polygon, centroid " << g.transpose();
  }
  EXPECT_NEAR(area, polygon_area, 1e-5);
}

TEST(MeshLoader, ZeroAreaTrianglesAreDroppedAndCounted) {
  const std::string obj = std::string(kBoxObj) + "v 0.5 0 0\nf 1 9 2\nf 1 1 3\n";  // collinear, collapsed
  const LoadedMesh m = load_mesh(write_file("degenerate.obj", obj));
  EXPECT_EQ(m.triangles_read, 14u);
  EXPECT_EQ(m.degenerate_dropped, 2u);
  EXPECT_EQ(m.mesh.triangles.size(), 12u);
  EXPECT_EQ(m.mesh.vertices.size(), 8u);  // the unused vertex is gone
  expect_input_error([] { load_mesh(write_file("all-degenerate.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n")); },
                     {"all-degenerate.obj", "all 1 triangles have zero area"});
}

TEST(MeshLoader, PoseIsScaleThenRollPitchYawThenTranslate) {
  MeshPose pose;
  pose.scale = 2;
  pose.rpy = Vec3(0, 0, std::acos(-1.0) / 2);  // yaw 90°: x -> y
  pose.translation = Vec3(10, 0, 0);
  EXPECT_NEAR((pose.apply(Vec3(1, 0, 0)) - Vec3(10, 2, 0)).norm(), 0, 1e-15);
  pose.rpy = Vec3(std::acos(-1.0) / 2, 0, std::acos(-1.0) / 2);  // roll about x first, then yaw about z
  EXPECT_NEAR((pose.apply(Vec3(0, 1, 0)) - Vec3(10, 0, 2)).norm(), 0, 1e-15);
  EXPECT_NEAR((pose.apply(Vec3(0, 0, 1)) - Vec3(12, 0, 0)).norm(), 0, 1e-15);  // z -> -y -> x
  const LoadedMesh m = load_mesh(write_file("posed.obj", kBoxObj), pose);
  EXPECT_TRUE(m.topology.closed());
  const auto box = bounding_box(m.mesh);
  EXPECT_NEAR((box.sizes() - Vec3(2, 2, 2)).norm(), 0, 1e-12);

  MeshPose bad;
  bad.scale = -1;
  expect_input_error([&] { load_mesh(write_file("p.obj", kBoxObj), bad); }, {"--scale", "> 0"});
  bad.scale = 1;
  bad.rpy.x() = std::nan("");
  expect_input_error([&] { load_mesh(write_file("p.obj", kBoxObj), bad); }, {"--rotate-rpy", "finite"});
  bad.rpy.x() = 0;
  bad.translation.z() = INFINITY;
  expect_input_error([&] { load_mesh(write_file("p.obj", kBoxObj), bad); }, {"--translate", "finite"});
}

TEST(MeshLoader, BadFilesGiveOneLineErrorsNamingFileAndRule) {
  expect_input_error([] { load_mesh("/nonexistent/mesh.ply"); }, {"/nonexistent/mesh.ply", "no such file"});
  expect_input_error([] { load_mesh(cdecom::testing::scratch_dir().string()); }, {"no such file"});
  expect_input_error([] { load_mesh(write_file("empty.stl", "")); }, {"empty.stl", "file is empty"});
  expect_input_error([] { load_mesh(write_file("nan.obj", "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n")); },
                     {"nan.obj", "vertex", "finite"});
  expect_input_error([] { load_mesh(write_file("inf.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1e999 0\n3 0 1 2\n")); },
                     {"inf.off", "finite"});
  expect_input_error(
      [] {
        load_mesh(write_file("nan.ply",
                             "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                             "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                             "end_header\n0 0 0\n1 0 0\nnan 1 0\n3 0 1 2\n"));
      },
      {"nan.ply", "finite"});
  expect_input_error([] { load_mesh(write_file("points.obj", "v 0 0 0\nv 1 0 0\np 1\np 2\n")); },
                     {"points.obj", "no"});
  expect_input_error([] { load_mesh(write_file("short-face.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\nf 1 2 3\n")); },
                     {"short-face.obj", "line 4", "at least 3 vertices"});
  expect_input_error([] { load_mesh(write_file("badindex.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n")); },
                     {"badindex.obj", "cannot read mesh"});
  expect_input_error([] { load_mesh(write_file("garbage.ply", "ply\nthis is not a header\n")); },
                     {"garbage.ply"});
  expect_input_error(
      [] {
        load_mesh(write_file("huge.ply",
                             "ply\nformat ascii 1.0\nelement vertex 99999999999\nproperty float x\nproperty float y\n"
                             "property float z\nend_header\n0 0 0\n"));
      },
      {"huge.ply", "header declares 99999999999 elements"});
  expect_input_error([] { load_mesh(write_file("notes.txt", "hello\n")); }, {"notes.txt", "cannot read mesh"});
}

TEST(MeshLoader, EveryFileOfAssimpsInvalidSetIsAClearError) {
  const std::filesystem::path dir = dataset("assimp-invalid");
  ASSERT_TRUE(std::filesystem::is_directory(dir)) << dir << " missing: run scripts/fetch-datasets";
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    ++files;
    const std::string path = entry.path().string();
    expect_input_error([&] { load_mesh(path); }, {path});
  }
  // The one that made assimp reserve 16 GB is now refused from its header.
  expect_input_error([&] { load_mesh((dir / "OutOfMemory.off").string()); }, {"header declares", "bytes"});
  EXPECT_EQ(files, 15);  // 14 broken models and their readme, as Debian's assimp-testmodels ships them
}

TEST(MeshLoader, PapersTeapotAndBunny) {
  const std::string teapot = dataset("teapot.dae"), bunny = dataset("bunny.ply");
  ASSERT_TRUE(std::filesystem::exists(teapot)) << "run scripts/fetch-datasets";
  const LoadedMesh t = load_mesh(teapot);
  EXPECT_EQ(t.source_meshes, 1u);
  EXPECT_EQ(t.triangles_read, 1024u);
  EXPECT_EQ(t.degenerate_dropped, 32u);
  EXPECT_EQ(t.mesh.triangles.size(), 992u);
  EXPECT_EQ(t.mesh.vertices.size(), 529u);
  EXPECT_FALSE(t.topology.closed());
  EXPECT_EQ(t.topology.boundary_edges, 64u);
  EXPECT_NEAR(bounding_box(t.mesh).sizes().x(), 139.9257, 1e-3);  // file units, about 140 long

  const LoadedMesh b = load_mesh(bunny);
  EXPECT_EQ(b.triangles_read, 3851u);
  EXPECT_EQ(b.mesh.triangles.size(), 3851u);
  EXPECT_FALSE(b.topology.closed());
  EXPECT_EQ(b.topology.boundary_edges, 60u);
  EXPECT_EQ(b.topology.non_manifold_edges, 141u);
  EXPECT_NEAR(bounding_box(b.mesh).sizes().x(), 0.155, 1e-3);  // metres

  const LoadedMesh big = load_mesh(dataset("bunny-69k.obj"));
  EXPECT_EQ(big.mesh.triangles.size(), 69666u);
}
