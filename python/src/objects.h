#pragma once
// The Python-side objects: an arm description, a mesh (shared, so NumPy views can keep it
// alive) and a scene. The query classes (bind_queries.cpp) take them.
#include <pybind11/pybind11.h>

#include <memory>
#include <string>

#include "cdecom/io/arm_description.h"
#include "cdecom/io/scene.h"
#include "cdecom/mesh/triangle_mesh.h"

namespace cdecom::python {

namespace py = pybind11;

struct PyMesh {
  std::shared_ptr<const TriangleMesh> mesh;
  bool closed = false;
  std::string path;  // the file it came from ("" when built from arrays or by tessellate)
  std::size_t triangles_read = 0, degenerate_dropped = 0;
};

// Checks closedness (analyze_topology) and wraps.
PyMesh wrap_mesh(TriangleMesh mesh, const std::string& path);

struct PyScene {
  std::string name, path, object_source;
  ArmDescription arm;
  PyMesh mesh;
};

void bind_objects(py::module_& m);
void bind_queries(py::module_& m);

}  // namespace cdecom::python
