// cdecom plan: one planning query (issue 12 item 7, motion-and-planning.md §5) in a scene with a
// planner, a collision method and a motion validator; writes the path as a configuration table
// and prints the certified verdict of every edge (§3). Exit 0: a path was written (correct or
// not: the verdict says); 1: no exact solution within the time; 2: bad input.
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cstdio>
#include <filesystem>

#include "cdecom/error.h"
#include "cdecom/io/atomic_file.h"
#include "cdecom/io/configuration_table.h"
#include "cdecom/io/scene.h"
#include "cdecom/planning/planning_context.h"
#include "cdecom/planning/path_table.h"
#include "commands.h"
#include "options.h"

namespace cdecom::cli {

namespace {

// Row `row` (1-based; 0: the table must have one row) of a configuration table.
Arm table_row(const std::string& path, std::size_t row, const ArmDescription& arm, CapModel caps,
              const std::string& option) {
  const std::vector<ConfigurationRow> rows = load_configuration_table(path, arm, caps);
  if (row == 0 && rows.size() != 1)
    throw InputError(path + ": has " + std::to_string(rows.size()) + " configurations; " + option +
                     " takes one (or give --row K)");
  const std::size_t k = row == 0 ? 1 : row;
  if (k > rows.size())
    throw InputError(path + ": --row " + std::to_string(k) + ": the table has " + std::to_string(rows.size()) +
                     " configurations");
  Arm q;
  q.sections = rows[k - 1].sections;
  return q;
}

std::size_t parse_count(const std::string& text, const std::string& option, double lo, double hi) {
  const double v = parse_double(text, option);
  if (v != static_cast<double>(static_cast<long long>(v)) || v < lo || v > hi)
    throw InputError(option + ": must be an integer from " + std::to_string(static_cast<long long>(lo)) + " to " +
                     std::to_string(static_cast<long long>(hi)));
  return static_cast<std::size_t>(v);
}

}  // namespace

int plan(int argc, char** argv) {
  const Options opts =
      parse_options(argc, argv, 2,
                    {"--scene", "--start", "--goal", "--row", "--planner", "--method", "--motion", "--time", "--out",
                     "--seed", "--caps", "--edges-out", "--scene-out"},
                    {"--self-collision"});
  if (!opts.positional.empty())
    throw InputError("plan: unexpected argument '" + opts.positional[0] + "' (see --help)");
  // OMPL's seed must be set before any of its random generators exists (ompl/util/RandomNumbers.h).
  const std::size_t seed = parse_count(opts.get("--seed", "1"), "--seed", 1, 4294967295.0);
  ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed));
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const CapModel caps = cap_model_from_string(opts.get("--caps", "flat"));
  const double seconds = parse_double(opts.require("--time"), "--time");
  if (!(seconds > 0 && seconds <= 86400)) throw InputError("--time: must be in (0, 86400] seconds");
  const std::string out_path = opts.require("--out");
  const std::string planner_name = opts.require("--planner");
  const std::size_t row = opts.has("--row") ? parse_count(opts.get("--row"), "--row", 1, 1e9) : 0;
  const std::string method = opts.get("--method", "exact");
  const std::string motion = opts.get("--motion", method == "exact" ? "certified" : "ompl-discrete:0.01");
  planning::require_planner_name(planner_name);  // an unknown planner fails before the scene is loaded
  const Scene scene = load_scene(opts.require("--scene"));
  const Arm start = table_row(opts.require("--start"), row, scene.arm, caps, "--start");
  const Arm goal = table_row(opts.require("--goal"), row, scene.arm, caps, "--goal");

  planning::PlanningChecks checks;
  checks.self_collision = opts.has("--self-collision");
  auto ctx = planning::make_planning_context(scene, method, motion, caps, checks);
  const planning::PlanningContext::Endpoints ends = ctx->set_problem(start, goal);
  if (ends != planning::PlanningContext::Endpoints::accepted) {
    // Free by the exact reference, but this (conservative) method's model collides there: no plan.
    std::printf("plan: method %s rejects the %s (its model collides there, the exact reference does not): no path\n",
                method.c_str(), ends == planning::PlanningContext::Endpoints::start_rejected ? "start" : "goal");
    return 1;
  }
  ctx->setup->setPlanner(planning::make_planner(planner_name, ctx->setup->getSpaceInformation()));
  ctx->setup->setup();
  ctx->counters->reset();
  const ompl::base::PlannerStatus status = ctx->setup->solve(seconds);
  const double plan_seconds = ctx->setup->getLastPlanComputationTime();
  std::printf("plan: scene %s, planner %s, method %s, motion %s, seed %zu, self_collision %s\n", scene.name.c_str(),
              planner_name.c_str(), method.c_str(), motion.c_str(), seed, ctx->checks.self_collision_column().c_str());
  std::printf("planning: %s in %.3f s (%zu state checks, %zu certified motion checks, %.3f s checking)\n",
              status.asString().c_str(), plan_seconds, ctx->counters->state_checks, ctx->counters->motion_checks,
              ctx->counters->seconds());
  if (status != ompl::base::PlannerStatus::EXACT_SOLUTION) {
    std::printf("no path written: no exact solution within %g s\n", seconds);
    return 1;
  }
  const ompl::geometric::PathGeometric& path = ctx->setup->getSolutionPath();
  const std::vector<Arm> states = ctx->path_states(path);
  write_file_atomically(out_path, planning::path_table(states));
  if (opts.has("--edges-out")) {
    const std::string prefix = opts.get("--edges-out");
    write_file_atomically(prefix + ".from.csv", planning::path_edges_from(states));
    write_file_atomically(prefix + ".to.csv", planning::path_edges_to(states));
  }
  if (opts.has("--scene-out")) write_file_atomically(opts.get("--scene-out"), planning::obj_text(scene.object));
  const planning::PathCertificate c = ctx->certify(path);
  std::printf("path: %zu states, %zu edges, length %.6g, written to %s\n", states.size(), c.edges, path.length(),
              out_path.c_str());
  if (c.correct)
    std::printf("certified: correct (every edge certified free; clearance >= %.3g m; %zu distance queries)\n",
                c.clearance_bound, c.queries);
  else
    std::printf("certified: NOT correct (%zu of %zu edges collide%s; first: edge %ld, rows %ld-%ld, at tau %.9g)\n",
                c.colliding_edges, c.edges, c.exhausted ? " or were undecided within the budget" : "",
                c.first_colliding_edge + 1, c.first_colliding_edge + 1, c.first_colliding_edge + 2, c.witness_tau);
  return 0;
}

}  // namespace cdecom::cli
