// Arm, Mesh, Scene and load_mesh: the io layer for Python, with the CLI's validation and messages.
#include <pybind11/numpy.h>
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <vector>

#include "cdecom/error.h"
#include "cdecom/io/mesh_loader.h"
#include "cdecom/io/random_configurations.h"
#include "cdecom/mesh/topology.h"
#include "convert.h"
#include "objects.h"

namespace cdecom::python {

static_assert(sizeof(Vec3) == 3 * sizeof(double), "vertices are viewed as an (n, 3) float64 array");
static_assert(sizeof(std::array<int, 3>) == 3 * sizeof(int), "triangles are viewed as an (n, 3) int32 array");

PyMesh wrap_mesh(TriangleMesh mesh, const std::string& path) {
  PyMesh out;
  out.closed = analyze_topology(mesh).closed();
  out.path = path;
  out.mesh = std::make_shared<const TriangleMesh>(std::move(mesh));
  return out;
}

namespace {

// A read-only NumPy view of `n` rows of 3 values of T starting at `data`, keeping `owner` alive.
template <class T>
py::array view_rows(const T* data, std::size_t n, std::size_t row_bytes, py::handle owner) {
  py::array_t<T> a({static_cast<py::ssize_t>(n), py::ssize_t{3}},
                   {static_cast<py::ssize_t>(row_bytes), static_cast<py::ssize_t>(sizeof(T))}, data, owner);
  a.attr("setflags")(py::arg("write") = false);
  return std::move(a);
}

// Optional per-section values for Arm(...): None, or one number per section.
std::optional<std::vector<double>> per_section(const py::object& v, std::size_t n, const std::string& what) {
  if (v.is_none()) return std::nullopt;
  py::array_t<double, py::array::c_style> a = real_array(v, "Arm: " + what);
  if (a.ndim() != 1 || static_cast<std::size_t>(a.shape(0)) != n)
    throw InputError("Arm: " + what + ": expected one value per section (" + std::to_string(n) + ")");
  return std::vector<double>(a.data(), a.data() + n);
}

// Arm(...) goes through the JSON reader, so its rules and messages are the arm file's.
ArmDescription make_arm(const py::object& radii, const py::object& length_min, const py::object& length_max,
                        const py::object& curvature_max, const std::string& name) {
  py::array_t<double, py::array::c_style> r = real_array(radii, "Arm: radii");
  if (r.ndim() != 1 || r.shape(0) == 0) throw InputError("Arm: radii: expected a non-empty 1-D sequence");
  const std::size_t n = static_cast<std::size_t>(r.shape(0));
  const std::optional<std::vector<double>> lo = per_section(length_min, n, "length_min"),
                                           hi = per_section(length_max, n, "length_max"),
                                           cm = per_section(curvature_max, n, "curvature_max");
  nlohmann::json doc;
  doc["name"] = name;
  doc["sections"] = nlohmann::json::array();
  auto put = [](nlohmann::json& s, const char* key, double v, std::size_t i) {
    // JSON has no NaN or Inf: name the element here with the reader's wording.
    if (!std::isfinite(v)) {
      std::ostringstream m;
      m << "Arm: sections[" << i << "]." << key << ": must be a finite number (got " << v << ")";
      throw InputError(m.str());
    }
    s[key] = v;
  };
  for (std::size_t i = 0; i < n; ++i) {
    nlohmann::json s = nlohmann::json::object();
    put(s, "radius", r.data()[i], i);
    if (lo) put(s, "length_min", (*lo)[i], i);
    if (hi) put(s, "length_max", (*hi)[i], i);
    if (cm) put(s, "curvature_max", (*cm)[i], i);
    doc["sections"].push_back(s);
  }
  return parse_arm_description(doc.dump(), "Arm");
}

py::object optional_list(const ArmDescription& a, std::optional<double> SectionShape::*field) {
  std::vector<double> v;
  for (const SectionShape& s : a.sections) {
    if (!(s.*field)) return py::none();
    v.push_back(*(s.*field));
  }
  return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
}

// Mesh(vertices, triangles): the loader's rules for arrays (finite coordinates, indices in range,
// no zero-area triangle, at least one triangle), each failure naming the element.
PyMesh mesh_from_arrays(const py::object& vertices, const py::object& triangles) {
  py::array_t<double, py::array::c_style> v = real_array(vertices, "Mesh: vertices");
  if (v.ndim() != 2 || v.shape(1) != 3) throw InputError("Mesh: vertices: expected shape (n, 3)");
  py::array t = py::array::ensure(triangles);
  if (!t || (t.dtype().kind() != 'i' && t.dtype().kind() != 'u'))
    throw py::type_error("Mesh: triangles: expected an integer array of shape (k, 3)");
  py::array_t<long long, py::array::c_style | py::array::forcecast> ti =
      py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(t);
  if (ti.ndim() != 2 || ti.shape(1) != 3) throw InputError("Mesh: triangles: expected shape (k, 3)");
  if (ti.shape(0) == 0) throw InputError("Mesh: triangles: a mesh needs at least one triangle");
  TriangleMesh mesh;
  const std::size_t nv = static_cast<std::size_t>(v.shape(0));
  for (std::size_t i = 0; i < nv; ++i) {
    const Vec3 p(v.data()[3 * i], v.data()[3 * i + 1], v.data()[3 * i + 2]);
    if (!p.allFinite()) throw InputError("Mesh: vertices[" + std::to_string(i) + "]: coordinates must be finite");
    mesh.vertices.push_back(p);
  }
  for (py::ssize_t k = 0; k < ti.shape(0); ++k) {
    std::array<int, 3> tri{};
    for (int j = 0; j < 3; ++j) {
      const long long idx = ti.data()[3 * k + j];
      if (idx < 0 || idx >= static_cast<long long>(nv))
        throw InputError("Mesh: triangles[" + std::to_string(k) + "]: index " + std::to_string(idx) +
                         " out of range (" + std::to_string(nv) + " vertices)");
      tri[j] = static_cast<int>(idx);
    }
    const Vec3& a = mesh.vertices[tri[0]];
    if ((mesh.vertices[tri[1]] - a).cross(mesh.vertices[tri[2]] - a).squaredNorm() == 0)
      throw InputError("Mesh: triangles[" + std::to_string(k) + "]: zero area (degenerate triangle)");
    mesh.triangles.push_back(tri);
  }
  return wrap_mesh(std::move(mesh), "");
}

Vec3 vec3_arg(const py::object& v, const std::string& what) {
  py::array_t<double, py::array::c_style> a = real_array(v, what);
  if (a.ndim() != 1 || a.shape(0) != 3) throw InputError(what + ": expected three numbers");
  return Vec3(a.data()[0], a.data()[1], a.data()[2]);
}

}  // namespace

void bind_objects(py::module_& m) {
  py::class_<ArmDescription>(m, "Arm", R"doc(
An arm: n sections with tube radii and optional ranges for random sampling.

Arm(radii, length_min=None, length_max=None, curvature_max=None, name="") takes one value per
section for each argument (metres, 1/m); the rules and messages are those of the arm JSON file.
A configuration of this arm is a float64 array of shape (3n,) [kappa1, s1, phi1, kappa2, ...],
or (m, 3n) for m configurations.)doc")
      .def(py::init(&make_arm), py::arg("radii"), py::arg("length_min") = py::none(),
           py::arg("length_max") = py::none(), py::arg("curvature_max") = py::none(), py::arg("name") = "")
      .def_static("from_json", &load_arm_description, py::arg("path"),
                  "Reads an arm description file (the --arm file of cdecom check).")
      .def_property_readonly("sections", [](const ArmDescription& a) { return a.sections.size(); },
                             "Number of sections n.")
      .def_property_readonly("dof", [](const ArmDescription& a) { return 3 * a.sections.size(); },
                             "Values per configuration, 3n.")
      .def_property_readonly("name", [](const ArmDescription& a) { return a.name; })
      .def_property_readonly("radii", [](const ArmDescription& a) {
        const std::vector<double> r = radii_of(a);
        return py::array_t<double>(static_cast<py::ssize_t>(r.size()), r.data());
      }, "Tube radii w (a copy).")
      .def_property_readonly("length_min", [](const ArmDescription& a) { return optional_list(a, &SectionShape::length_min); })
      .def_property_readonly("length_max", [](const ArmDescription& a) { return optional_list(a, &SectionShape::length_max); })
      .def_property_readonly("curvature_max", [](const ArmDescription& a) { return optional_list(a, &SectionShape::curvature_max); })
      .def("random", [](const ArmDescription& a, std::size_t count, std::uint64_t seed) {
        const std::vector<Arm> arms = random_configurations(a, count, seed);
        const std::size_t n = a.sections.size();
        py::array_t<double> out({static_cast<py::ssize_t>(count), static_cast<py::ssize_t>(3 * n)});
        double* o = out.mutable_data();
        for (const Arm& arm : arms)
          for (const Section& s : arm.sections) {
            *o++ = s.kappa;
            *o++ = s.s;
            *o++ = s.phi;
          }
        return out;
      }, py::arg("count"), py::arg("seed"), R"doc(
Seeded random configurations within the ranges, shape (count, 3n): the same set the C++
random_configurations (and cdecom validate --set random:N) gives for this seed.)doc")
      .def("__repr__", [](const ArmDescription& a) {
        std::ostringstream s;
        s << "cdecom.Arm(" << a.sections.size() << " sections, radii [";
        for (std::size_t i = 0; i < a.sections.size(); ++i) s << (i ? ", " : "") << a.sections[i].radius;
        s << "])";
        return s.str();
      });

  py::class_<PyMesh>(m, "Mesh", R"doc(
A triangle mesh in world coordinates (pose applied).

vertices (n, 3) float64 and triangles (k, 3) int32 are read-only NumPy VIEWS of the mesh's own
storage (no copy; they keep the mesh alive). closed: watertight and consistently oriented, so
the object is a solid and containment counts. Mesh(vertices, triangles) builds one from arrays
(copied, validated like a loaded file).)doc")
      .def(py::init(&mesh_from_arrays), py::arg("vertices"), py::arg("triangles"))
      .def_property_readonly("vertices", [](py::object self) {
        const PyMesh& pm = self.cast<const PyMesh&>();
        return view_rows<double>(pm.mesh->vertices.front().data(), pm.mesh->vertices.size(), sizeof(Vec3), self);
      })
      .def_property_readonly("triangles", [](py::object self) {
        const PyMesh& pm = self.cast<const PyMesh&>();
        return view_rows<int>(pm.mesh->triangles.front().data(), pm.mesh->triangles.size(),
                              sizeof(std::array<int, 3>), self);
      })
      .def_readonly("closed", &PyMesh::closed)
      .def_readonly("path", &PyMesh::path)
      .def_readonly("triangles_read", &PyMesh::triangles_read, "Triangles in the file before dropping.")
      .def_readonly("degenerate_dropped", &PyMesh::degenerate_dropped, "Zero-area triangles dropped on load.")
      .def("bounds", [](const PyMesh& pm) {
        const Eigen::AlignedBox3d b = bounding_box(*pm.mesh);
        return py::make_tuple(Vec3(b.min()), Vec3(b.max()));
      }, "(min, max) corners of the axis-aligned bounding box.")
      .def("__len__", [](const PyMesh& pm) { return pm.mesh->triangles.size(); })
      .def("__repr__", [](const PyMesh& pm) {
        return "cdecom.Mesh(" + std::to_string(pm.mesh->vertices.size()) + " vertices, " +
               std::to_string(pm.mesh->triangles.size()) + " triangles, " + (pm.closed ? "closed" : "open") + ")";
      });

  m.def("load_mesh", [](const std::string& path, double scale, const py::object& rpy, const py::object& translate) {
    MeshPose pose;
    pose.scale = scale;
    pose.rpy = vec3_arg(rpy, "rotate_rpy");
    pose.translation = vec3_arg(translate, "translate");
    LoadedMesh l = load_mesh(path, pose);
    PyMesh out = wrap_mesh(std::move(l.mesh), l.path);
    out.triangles_read = l.triangles_read;
    out.degenerate_dropped = l.degenerate_dropped;
    return out;
  }, py::arg("path"), py::kw_only(), py::arg("scale") = 1.0,
     py::arg("rotate_rpy") = py::make_tuple(0.0, 0.0, 0.0), py::arg("translate") = py::make_tuple(0.0, 0.0, 0.0),
     R"doc(
Loads a mesh file through assimp (PLY, OBJ, STL, OFF, Collada, glTF, ...), as cdecom mesh-info and
cdecom check do: scale first, then roll-pitch-yaw about fixed x, y, z (radians), then translate
(metres). Zero-area triangles are dropped, identical vertices welded. Raises cdecom.InputError
with the CLI's one-line message for a missing, empty or malformed file or an invalid pose.)doc");

  py::class_<PyScene>(m, "Scene", R"doc(
A scene file (datasets/scenes/*.json): an arm description and one posed object.)doc")
      .def_static("from_json", [](const std::string& path) {
        Scene s = load_scene(path);
        PyScene out;
        out.name = s.name;
        out.path = s.path;
        out.object_source = s.object_source;
        out.arm = s.arm;
        out.mesh = wrap_mesh(std::move(s.object), s.object_source);
        out.mesh.closed = s.closed;  // the scene's own verdict (the same topology test)
        return out;
      }, py::arg("path"))
      .def_readonly("name", &PyScene::name)
      .def_readonly("path", &PyScene::path)
      .def_readonly("object_source", &PyScene::object_source)
      .def_readonly("arm", &PyScene::arm)
      .def_readonly("mesh", &PyScene::mesh)
      .def_property_readonly("closed", [](const PyScene& s) { return s.mesh.closed; })
      .def("__repr__", [](const PyScene& s) {
        return "cdecom.Scene('" + s.name + "', " + std::to_string(s.arm.sections.size()) + " sections, " +
               std::to_string(s.mesh.mesh->triangles.size()) + " triangles)";
      });
}

}  // namespace cdecom::python
