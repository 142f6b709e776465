// make_planning_problems: seeded start/goal pairs for one scene (issue 12 item 4). Starts and goals
// are uniform random configurations in the arm's ranges (io's random_configurations) whose exact
// clearance is at least --min-clearance and whose tip lies in the given box; pair k joins the k-th
// accepted start to the k-th accepted goal. Writes START.csv and GOAL.csv (row k of each: problem
// k), the tables `cdecom plan --row K` and bench_planning read. Exit 2 on bad input or when too
// few configurations are found within --max-samples.
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "cdecom/error.h"
#include "cdecom/io/atomic_file.h"
#include "cdecom/io/random_configurations.h"
#include "cdecom/io/scene.h"
#include "cdecom/kinematics/forward.h"
#include "cdecom/planning/path_table.h"
#include "cdecom/query/arm_mesh.h"

namespace {

using namespace cdecom;

double number(const std::string& text, const std::string& option) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v)) throw InputError(option + ": '" + text + "' is not a number");
  return v;
}

// "x0,y0,z0,x1,y1,z1"
Eigen::AlignedBox3d box(const std::string& text, const std::string& option) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) v.push_back(number(item, option));
  if (v.size() != 6 || v[0] > v[3] || v[1] > v[4] || v[2] > v[5])
    throw InputError(option + ": must be x0,y0,z0,x1,y1,z1 with x0 <= x1, y0 <= y1, z0 <= z1");
  return Eigen::AlignedBox3d(Vec3(v[0], v[1], v[2]), Vec3(v[3], v[4], v[5]));
}

int run(int argc, char** argv) {
  std::string scene_path, start_out, goal_out, start_box = "-9,-9,-9,9,9,9", goal_box = "-9,-9,-9,9,9,9";
  double count = 5, seed = 1, min_clearance = 0.01, max_samples = 2e6;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (i + 1 >= argc) throw InputError(a + ": needs a value (or unknown option)");
    const std::string v = argv[++i];
    if (a == "--scene") scene_path = v;
    else if (a == "--count") count = number(v, a);
    else if (a == "--seed") seed = number(v, a);
    else if (a == "--min-clearance") min_clearance = number(v, a);
    else if (a == "--max-samples") max_samples = number(v, a);
    else if (a == "--start-tip") start_box = v;
    else if (a == "--goal-tip") goal_box = v;
    else if (a == "--out-start") start_out = v;
    else if (a == "--out-goal") goal_out = v;
    else throw InputError(a + ": unknown option");
  }
  if (scene_path.empty() || start_out.empty() || goal_out.empty())
    throw InputError("--scene, --out-start and --out-goal are required");
  if (count < 1 || count > 1e4 || count != static_cast<int>(count)) throw InputError("--count: an integer 1..10000");
  if (seed < 0 || seed > 4294967295.0 || seed != static_cast<double>(static_cast<long long>(seed)))
    throw InputError("--seed: an integer 0..4294967295");
  const Eigen::AlignedBox3d sbox = box(start_box, "--start-tip"), gbox = box(goal_box, "--goal-tip");
  const Scene scene = load_scene(scene_path);
  const ExactObject object = prepare_object(scene.object);
  const std::size_t n = static_cast<std::size_t>(count);
  std::vector<Arm> starts, goals;
  std::size_t sampled = 0;
  const std::size_t batch = 20000;
  for (std::uint64_t round = 0; (starts.size() < n || goals.size() < n) && sampled < max_samples; ++round) {
    // Seeds of successive batches: the seed's own stream, then seed + round·2^32, reproducible.
    for (const Arm& q : random_configurations(scene.arm, batch, static_cast<std::uint64_t>(seed) + (round << 32))) {
      ++sampled;
      const Vec3 tip = forward_kinematics(q).tip.back().translation();
      const bool want_start = starts.size() < n && sbox.contains(tip);
      const bool want_goal = goals.size() < n && gbox.contains(tip);
      if (!want_start && !want_goal) continue;
      if (distance(q, CapModel::flat, object).distance < min_clearance) continue;
      // A configuration in both boxes goes to the list that is shorter, so the two stay distinct.
      if (want_start && (!want_goal || starts.size() <= goals.size()))
        starts.push_back(q);
      else
        goals.push_back(q);
    }
  }
  if (starts.size() < n || goals.size() < n)
    throw InputError(scene_path + ": found " + std::to_string(starts.size()) + " starts and " +
                     std::to_string(goals.size()) + " goals of " + std::to_string(n) + " in " +
                     std::to_string(sampled) + " samples (loosen the boxes or --min-clearance)");
  write_file_atomically(start_out, planning::path_table(starts));
  write_file_atomically(goal_out, planning::path_table(goals));
  std::fprintf(stderr, "make_planning_problems: %s: %zu problems from %zu samples\n", scene.name.c_str(), n, sampled);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const cdecom::InputError& e) {
    std::fprintf(stderr, "make_planning_problems: error: %s\n", e.what());
    return 2;
  }
}
