#pragma once
// Shared pieces of the benchmark harness (bench_methods, bench_tool): profiles, scenes, the
// versioned configuration files under datasets/configs, per-section sub-arms, statistics.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "cdecom/arm.h"
#include "cdecom/io/scene.h"
#include "cdecom/mesh/triangle_mesh.h"

namespace cdecom::harness {

// How much a run measures. smoke: seconds, for the CTest pipeline test; default: the README's
// scripts/reproduce (≤ 20 min on 2 cores with the build); full: the paper-size sweep.
struct Profile {
  std::string name;
  int paper_repetitions = 0;        // single-shot repetitions per paper configuration (Tables II, III)
  std::size_t random100 = 0;        // configurations of Table IV used (100 except smoke)
  int warm_repeats = 0;             // repeated queries per configuration for the warm figure
  std::size_t sweep_random = 0;     // random configurations per sweep point
  std::size_t sweep_near = 0;       // near-contact configurations per sweep point (oracle-certified)
  double near_band = 0.05;          // relative to the smallest section radius
  std::vector<int> triangles;       // N per section for the mesh / point methods
  std::vector<int> capsules;        // K per section
  std::vector<int> voxels_mm;       // voxel edge R (mm) of fcl-octree:R:16
  std::vector<int> headline_triangles;  // N of the interleaved headline comparison
  std::vector<std::string> sweep_scenes;
  std::vector<std::string> paper_methods;  // methods in Tables I-IV
  std::vector<int> sphere_triangles;       // object-resolution sweep (exact)
  bool bunny69k = true;
  std::vector<int> decimations;            // CGAL decimations of the 69k bunny (target triangles)
  std::size_t object_configs = 0;   // configurations per object-scaling point
};

Profile profile_by_name(const std::string& name);  // throws InputError for an unknown name

// Datasets folder of the source tree (compiled in).
std::string datasets_dir();

// Scene by name (datasets/scenes/NAME.json), cached.
const Scene& scene(const std::string& name);

// The 69k-triangle bunny (datasets/cache/bunny-69k.obj) posed onto the bunny scene's object
// (same turn, largest extent and box centre), for object-resolution runs.
TriangleMesh bunny69k_like_scene();

// Configurations of a versioned file under datasets/configs (w from the scene's arm).
std::vector<Arm> load_configs(const std::string& file, const Scene& scene);

// Section i alone as a one-section arm starting at its frame F_i (for per-section collision and
// per-section tessellation). Checked against the full arm's kinematics.
Arm section_arm(const Arm& arm, std::size_t i);

// Percentile p ∈ [0, 1] (linear interpolation); NaN for an empty sample.
double percentile(std::vector<double> v, double p);
double mean(const std::vector<double>& v);

// Writes configurations with the `cdecom check` header, full precision.
std::string configs_csv(const std::vector<Arm>& arms);

}  // namespace cdecom::harness
