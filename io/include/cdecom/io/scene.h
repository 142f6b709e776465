#pragma once
// Scenes (versioned JSON files under datasets/scenes/): an arm description plus one object, either
// a mesh file with its pose or a procedural closed object, e.g.
//   {"name": "teapot", "arm": "../arms/octarm.json", "mesh": "../cache/teapot.dae",
//    "scale": 0.0025, "rotate_rpy": [0, 0, 0], "translate": [0.35, 0, 0.3]}
//   {"name": "sphere", "arm": "../arms/octarm.json",
//    "procedural": {"shape": "sphere", "centre": [0.3, 0, 0.5], "radius": 0.15, "triangles": 2000}}
// Relative paths are relative to the scene file.
#include <string>

#include "cdecom/io/arm_description.h"
#include "cdecom/io/mesh_loader.h"

namespace cdecom {

struct Scene {
  std::string name;
  std::string path;          // the scene file
  std::string object_source; // mesh file, or a description of the procedural object
  ArmDescription arm;
  TriangleMesh object;       // posed, in world coordinates
  bool closed = false;
};

// Throws InputError naming the scene file and the element.
Scene load_scene(const std::string& path);

}  // namespace cdecom
