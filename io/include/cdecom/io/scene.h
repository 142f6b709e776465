#pragma once
// Scenes (versioned JSON files under datasets/scenes/): an arm description plus one object, either
// a mesh file with its pose or a procedural closed object, e.g.
//   {"name": "teapot", "arm": "../arms/octarm.json", "mesh": "../cache/teapot.dae",
//    "scale": 0.0025, "rotate_rpy": [0, 0, 0], "translate": [0.35, 0, 0.3]}
//   {"name": "sphere", "arm": "../arms/octarm.json",
//    "procedural": {"shape": "sphere", "centre": [0.3, 0, 0.5], "radius": 0.15, "triangles": 2000}}
// or any number of such objects under "objects" (each {"name": ..., "mesh"|"procedural": ...} with
// the same pose keys), e.g. {"name": "shelf", "arm": "...", "objects": [{"name": "board",
// "procedural": {"shape": "box", ...}}, {"name": "teapot", "mesh": "...", "scale": 0.001}]}.
// Relative paths are relative to the scene file.
//
// Every method sees one world-space triangle soup (`object`, the objects appended in order). That
// is exact for a connected arm whose base point p_0 (the origin) lies outside every closed object:
// without a surface contact the arm is wholly inside or wholly outside each closed object, and it
// contains p_0, so containment never decides a verdict and the soup's own closedness (lost when one
// object is open, ambiguous where closed objects overlap) does not matter (exact-algorithm.md §5
// "Closed objects"). The loader therefore rejects a scene whose origin is inside a closed object.
#include <string>
#include <vector>

#include "cdecom/io/arm_description.h"
#include "cdecom/io/mesh_loader.h"

namespace cdecom {

struct SceneObject {
  std::string name;    // "objects[k].name", or the element "objects[k]" when unnamed
  std::string source;  // mesh file, or a description of the procedural object
  TriangleMesh mesh;   // posed, in world coordinates
  bool closed = false;
};

struct Scene {
  std::string name;
  std::string path;          // the scene file
  std::string object_source; // mesh file, or a description of the procedural object
  ArmDescription arm;
  TriangleMesh object;       // posed, in world coordinates: all objects appended in order
  bool closed = false;       // analyze_topology(object).closed()
  std::vector<SceneObject> objects;  // one for the single-object form
};

// Throws InputError naming the scene file and the element.
Scene load_scene(const std::string& path);

}  // namespace cdecom
