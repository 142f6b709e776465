// cdecom check-motion: motion k joins row k of FROM.csv to row k of TO.csv (the `check` format);
// certified (motion-and-planning.md §3) or discrete:R[:METHOD]. Everything is loaded and validated
// before the first query, and the table is written atomically, like `check`.
#include <chrono>
#include <cstdio>
#include <sstream>

#include "cdecom/error.h"
#include "cdecom/io/arm_description.h"
#include "cdecom/io/atomic_file.h"
#include "cdecom/io/configuration_table.h"
#include "cdecom/io/mesh_loader.h"
#include "cdecom/methods/motion_method.h"
#include "cdecom/motion/motion_bound.h"
#include "commands.h"
#include "options.h"

namespace cdecom::cli {

int check_motion(int argc, char** argv) {
  const Options opts = parse_options(argc, argv, 2,
                                     {"--arm", "--mesh", "--scale", "--translate", "--rotate-rpy", "--from", "--to",
                                      "--method", "--caps", "--out"},
                                     {"--self-collision"});
  if (!opts.positional.empty())
    throw InputError("check-motion: unexpected argument '" + opts.positional[0] + "' (see --help)");
  const CapModel caps = cap_model_from_string(opts.get("--caps", "flat"));
  // --self-collision: the verdict also counts self-collision; the object is then optional.
  const bool self = opts.has("--self-collision");
  const bool with_object = !self || opts.has("--mesh");
  std::unique_ptr<MotionMethod> method = make_motion_method(opts.get("--method", "certified"), caps, self);
  const ArmDescription arm = load_arm_description(opts.require("--arm"));
  const MeshPose pose = parse_pose(opts);
  LoadedMesh mesh;
  if (with_object) mesh = load_mesh(opts.require("--mesh"), pose);
  const std::string from_path = opts.require("--from"), to_path = opts.require("--to");
  const std::vector<ConfigurationRow> from = load_configuration_table(from_path, arm, caps);
  const std::vector<ConfigurationRow> to = load_configuration_table(to_path, arm, caps);
  if (from.size() != to.size())
    throw InputError(to_path + ": has " + std::to_string(to.size()) + " configurations but " + from_path + " has " +
                     std::to_string(from.size()) + " (row k of each is motion k)");
  std::vector<Arm> q0(from.size()), q1(to.size());
  for (std::size_t k = 0; k < from.size(); ++k) {
    q0[k].sections = from[k].sections;
    q1[k].sections = to[k].sections;
    try {
      validate_motion(q0[k], q1[k], caps);
    } catch (const InputError& e) {
      throw InputError(from_path + " / " + to_path + ": motion " + std::to_string(k + 1) + ": " + e.what());
    }
  }

  method->prepare_arm(arm);
  if (with_object) method->prepare(mesh.mesh);
  std::ostringstream out;
  out << "motion,collision,witness_tau,clearance_bound,queries,seconds\n";
  using Clock = std::chrono::steady_clock;
  auto last_report = Clock::now();
  char buf[160];
  for (std::size_t k = 0; k < q0.size(); ++k) {
    const auto t0 = Clock::now();
    const MotionVerdict v = method->check(q0[k], q1[k]);
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    std::snprintf(buf, sizeof buf, "%zu,%d,", k + 1, v.collision ? 1 : 0);
    out << buf;
    if (v.witness_tau) {
      std::snprintf(buf, sizeof buf, "%.17g", *v.witness_tau);
      out << buf;
    }
    out << ',';
    if (v.clearance_bound) {
      std::snprintf(buf, sizeof buf, "%.17g", *v.clearance_bound);
      out << buf;
    }
    std::snprintf(buf, sizeof buf, ",%zu,%.9g\n", v.queries, seconds);
    out << buf;
    if (v.exhausted)
      std::fprintf(stderr,
                   "check-motion: motion %zu: query budget spent with the clearance still undecided near tau %.6g; "
                   "reported as a collision (conservative)\n",
                   k + 1, v.witness_tau.value_or(0));
    if (std::chrono::duration<double>(Clock::now() - last_report).count() > 2.0) {
      last_report = Clock::now();
      std::fprintf(stderr, "check-motion: %zu/%zu motions\n", k + 1, q0.size());
    }
  }
  write_output(opts, out.str());
  return 0;
}

}  // namespace cdecom::cli
