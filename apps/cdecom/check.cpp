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
#include "cdecom/query/self_collision.h"
#include "commands.h"
#include "options.h"

namespace cdecom::cli {

int check(int argc, char** argv) {
  const Options opts = parse_options(
      argc, argv, 2,
      {"--arm", "--mesh", "--scale", "--translate", "--rotate-rpy", "--configs", "--method", "--caps", "--out"},
      {"--self-collision"});
  if (!opts.positional.empty())
    throw InputError("check: unexpected argument '" + opts.positional[0] + "' (see --help)");
  const CapModel caps = cap_model_from_string(opts.get("--caps", "flat"));
  // --self-collision adds the exact self query (query/self_collision.h) whatever --method is; the
  // object is then optional, and without one the environment columns stay empty.
  const bool self = opts.has("--self-collision");
  const bool with_object = !self || opts.has("--mesh");
  std::unique_ptr<Method> method = make_method(opts.get("--method", "exact"), caps);
  const ArmDescription arm = load_arm_description(opts.require("--arm"));
  const MeshPose pose = parse_pose(opts);
  LoadedMesh mesh;
  if (with_object) mesh = load_mesh(opts.require("--mesh"), pose);
  const std::vector<ConfigurationRow> rows = load_configuration_table(opts.require("--configs"), arm, caps);

  if (with_object) {
    method->prepare_arm(arm);
    method->prepare(mesh.mesh);
  }
  PreparedArm prepared;
  std::size_t lower_bounds = 0;
  std::ostringstream out;
  out << (self ? "config,collision,distance,seconds,self_collision,self_distance\n" : "config,collision,distance,seconds\n");
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto last_report = start;
  char buf[128];
  for (std::size_t k = 0; k < rows.size(); ++k) {
    Arm a;
    a.sections = rows[k].sections;
    // seconds: set_configuration plus the queries of this row (collide, and distance where the
    // method has one), i.e. the single-shot cost a planner pays per configuration.
    // With --self-collision, seconds also covers the self query.
    const auto t0 = Clock::now();
    bool hit = false;
    std::optional<double> d;
    if (with_object) {
      method->set_configuration(a);
      const Method::Answer answer = method->collide_and_distance();
      hit = answer.collision;
      d = answer.distance;
    }
    SelfDistance sd;
    if (self) {
      prepare_arm(a, caps, prepared);
      sd = self_distance(prepared);
      lower_bounds += !sd.exact;
    }
    const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    std::snprintf(buf, sizeof buf, "%zu,", k + 1);
    out << buf;
    if (with_object) out << (hit ? '1' : '0');
    out << ',';
    if (d) {
      std::snprintf(buf, sizeof buf, "%.17g", *d);
      out << buf;
    }
    std::snprintf(buf, sizeof buf, ",%.9g", seconds);
    out << buf;
    if (self) {
      // Appended after seconds so every earlier column keeps its position; +inf (a one-section
      // arm) is written as "inf".
      std::snprintf(buf, sizeof buf, ",%d,%.17g", sd.collision ? 1 : 0, sd.distance);
      out << buf;
    }
    out << '\n';
    if (std::chrono::duration<double>(Clock::now() - last_report).count() > 2.0) {
      last_report = Clock::now();
      std::fprintf(stderr, "check: %zu/%zu configurations\n", k + 1, rows.size());
    }
  }
  if (lower_bounds)
    std::fprintf(stderr,
                 "check: %zu configurations' flat-cap self_distance is a lower bound (closest pair at a cap; a "
                 "self_collision there is the conservative answer, README \"Self-collision\")\n",
                 lower_bounds);
  write_output(opts, out.str());
  return 0;
}

}  // namespace cdecom::cli
