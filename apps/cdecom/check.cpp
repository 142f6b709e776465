// cdecom check: the stable scripting interface (architecture.md "The command-line contract").
// Everything is loaded and validated before the first query, so bad input never leaves a partial
// table; the table itself is written atomically.
#include <chrono>
#include <cstdio>
#include <sstream>

#include "cdecom/error.h"
#include "cdecom/io/arm_description.h"
#include "cdecom/io/atomic_file.h"
#include "cdecom/io/configuration_table.h"
#include "cdecom/io/mesh_loader.h"
#include "cdecom/methods/method.h"
#include "commands.h"
#include "options.h"

namespace cdecom::cli {

int check(int argc, char** argv) {
  const Options opts = parse_options(
      argc, argv, 2,
      {"--arm", "--mesh", "--scale", "--translate", "--rotate-rpy", "--configs", "--method", "--caps", "--out"});
  if (!opts.positional.empty())
    throw InputError("check: unexpected argument '" + opts.positional[0] + "' (see --help)");
  const CapModel caps = cap_model_from_string(opts.get("--caps", "flat"));
  std::unique_ptr<Method> method = make_method(opts.get("--method", "exact"), caps);
  const ArmDescription arm = load_arm_description(opts.require("--arm"));
  const MeshPose pose = parse_pose(opts);
  const LoadedMesh mesh = load_mesh(opts.require("--mesh"), pose);
  const std::vector<ConfigurationRow> rows = load_configuration_table(opts.require("--configs"), arm, caps);

  method->prepare_arm(arm);
  method->prepare(mesh.mesh);
  std::ostringstream out;
  out << "config,collision,distance,seconds\n";
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto last_report = start;
  char buf[128];
  for (std::size_t k = 0; k < rows.size(); ++k) {
    Arm a;
    a.sections = rows[k].sections;
    // seconds: set_configuration plus the queries of this row (collide, and distance where the
    // method has one), i.e. the single-shot cost a planner pays per configuration.
    const auto t0 = Clock::now();
    method->set_configuration(a);
    const Method::Answer answer = method->collide_and_distance();
    const bool hit = answer.collision;
    const std::optional<double>& d = answer.distance;
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    std::snprintf(buf, sizeof buf, "%zu,%d,", k + 1, hit ? 1 : 0);
    out << buf;
    if (d) {
      std::snprintf(buf, sizeof buf, "%.17g", *d);
      out << buf;
    }
    std::snprintf(buf, sizeof buf, ",%.9g\n", seconds);
    out << buf;
    if (std::chrono::duration<double>(Clock::now() - last_report).count() > 2.0) {
      last_report = Clock::now();
      std::fprintf(stderr, "check: %zu/%zu configurations\n", k + 1, rows.size());
    }
  }
  write_output(opts, out.str());
  return 0;
}

}  // namespace cdecom::cli
