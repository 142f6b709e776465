// bench_planning: one planning experiment (motion-and-planning.md §5, issue 12 item 3) with OMPL's
// ompl::tools::Benchmark: a scene, one stored problem (row K of the start/goal tables), a collision
// method with its motion validator, the chosen planners, a fixed time limit and N runs seeded from
// --seed. Writes the OMPL benchmark log (ompl_benchmark_statistics turns it into Planner Arena's
// SQLite) and a CSV of runs with our columns (collision checks, time checking, certified
// correctness of the returned path). One experiment per process because OMPL's seed is global and
// can be set only before its first random generator: the driver (scripts/run_planning.py) runs the
// profiles, resumes, and makes the tables. Both files are written atomically. Exit 2 on bad input.
#include <ompl/geometric/PathGeometric.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerStatus.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/tools/benchmark/MachineSpecs.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cdecom/error.h"
#include "cdecom/io/atomic_file.h"
#include "cdecom/io/configuration_table.h"
#include "cdecom/io/scene.h"
#include "cdecom/planning/counted_planner.h"
#include "cdecom/planning/planning_context.h"

namespace {

using namespace cdecom;
namespace ot = ompl::tools;

const char* kUsage =
    "bench_planning --scene SCENE.json --problems PREFIX --row K --method M --motion certified|ompl-discrete:R\n"
    "               --planners P1,P2,... --time T --runs N --seed S --out-log F.log --out-runs F.csv\n"
    "               [--caps flat|round] [--problem-name NAME] [--self-collision]\n"
    "  PREFIX.start.csv / PREFIX.goal.csv: row K is the problem (datasets/problems/).\n";

double number(const std::string& text, const std::string& option) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v)) throw InputError(option + ": '" + text + "' is not a number");
  return v;
}

std::size_t integer(const std::string& text, const std::string& option, double lo, double hi) {
  const double v = number(text, option);
  if (v != std::floor(v) || v < lo || v > hi)
    throw InputError(option + ": must be an integer from " + std::to_string(static_cast<long long>(lo)) + " to " +
                     std::to_string(static_cast<long long>(hi)));
  return static_cast<std::size_t>(v);
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(item);
  return out;
}

Arm row_of(const std::string& path, std::size_t row, const ArmDescription& arm, CapModel caps) {
  const auto rows = load_configuration_table(path, arm, caps);
  if (row > rows.size())
    throw InputError(path + ": --row " + std::to_string(row) + ": the table has " + std::to_string(rows.size()) +
                     " configurations");
  Arm q;
  q.sections = rows[row - 1].sections;
  return q;
}

// The run properties we add to OMPL's (its log format: "name TYPE").
struct Extra {
  std::string key, column;
};
const std::vector<Extra> kExtra = {
    {"exact solution BOOLEAN", "exact_solution"},
    {"state checks INTEGER", "state_checks"},
    {"motion checks INTEGER", "motion_checks"},
    {"collision checks INTEGER", "collision_checks"},
    {"checking time REAL", "checking_time"},
    {"certified correct BOOLEAN", "certified_correct"},
    {"colliding edges INTEGER", "colliding_edges"},
    {"first colliding edge INTEGER", "first_colliding_edge"},
    {"witness tau REAL", "witness_tau"},
    {"path edges INTEGER", "path_edges"},
    {"certification queries INTEGER", "certification_queries"},
    {"certification time REAL", "certification_time"},
};
// OMPL's own properties we copy into the CSV.
const std::vector<Extra> kOmpl = {
    {"status ENUM", "status"},  // written as OMPL's name for it ("Exact solution", "Invalid goal state", ...)
    {"time REAL", "time"},
    {"solution length REAL", "length"},
    {"graph states INTEGER", "states"},
    {"graph motions INTEGER", "motions"},
};

// OMPL's text for a logged status (an enum value), for the CSV.
std::string status_name(const std::string& logged) {
  const int v = std::atoi(logged.c_str());
  if (v < 0 || v >= ompl::base::PlannerStatus::TYPE_COUNT) return logged;
  return ompl::base::PlannerStatus(static_cast<ompl::base::PlannerStatus::StatusType>(v)).asString();
}

std::string fmt(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

// OMPL's Benchmark with its run loop replaced: OMPL's own starts with SimpleSetup::print, whose
// printProperties estimates the valid-state probability and the average valid motion length from
// thousands of validity and motion checks (about 80 s with fcl-mesh:2000:refit per experiment,
// seen here), which measures nothing we report. This loop records OMPL's standard run properties
// (time, memory, status, solved, approximate solution, solution length/smoothness/clearance/
// segments, correct solution, graph states and motions, the planner's own properties) in the same
// CompleteExperiment, so saveResultsToFile writes OMPL's log format for ompl_benchmark_statistics.
// Differences: no progress properties, no memory limit (planners run in this thread), and the
// setup information is a short description instead of the sampled estimates.
// A problem whose start or goal the method rejects (planning_context.h: free by the exact
// reference, inside a conservative model) is recorded as runs the planners did not solve, with
// OMPL's status INVALID_START or INVALID_GOAL and no time, without running them: what they would
// return at once (or after timing out, for planners that never test the goal's validity).
class CheckedBenchmark : public ot::Benchmark {
 public:
  CheckedBenchmark(ompl::geometric::SimpleSetup& setup, const std::string& name, std::string info,
                   ompl::base::PlannerStatus::StatusType rejected)
      : ot::Benchmark(setup, name), info_(std::move(info)), rejected_(rejected) {}

  void benchmark(const Request& req) override {
    namespace ob = ompl::base;
    exp_.planners.clear();
    exp_.maxTime = req.maxTime;
    exp_.maxMem = req.maxMem;
    exp_.runCount = req.runCount;
    exp_.host = ompl::machine::getHostname();
    exp_.cpuInfo = ompl::machine::getCPUInfo();
    exp_.seed = ompl::RNG::getSeed();
    exp_.startTime = ompl::time::now();
    exp_.setupInfo = info_;
    const ob::SpaceInformationPtr& si = gsetup_->getSpaceInformation();
    for (const ob::PlannerPtr& planner : planners_) {
      PlannerExperiment pe;
      pe.name = "geometric_" + planner->getName();
      if (rejected_ != ob::PlannerStatus::UNKNOWN) {
        planner->params().getParams(pe.common);  // never set up: as constructed
        for (unsigned j = 0; j < req.runCount; ++j) {
          pe.runs.push_back(rejected_run());
          pe.runsProgressData.emplace_back();
        }
        exp_.planners.push_back(std::move(pe));
        continue;
      }
      gsetup_->setPlanner(planner);
      gsetup_->setup();
      planner->params().getParams(pe.common);  // after setup, which fills in defaults such as range
      for (unsigned j = 0; j < req.runCount; ++j) {
        planner->clear();
        gsetup_->getProblemDefinition()->clearSolutionPaths();
        if (preRun_) preRun_(planner);
        const ompl::machine::MemUsage_t mem0 = ompl::machine::getProcessMemoryUsage();
        const ompl::time::point t0 = ompl::time::now();
        const ob::PlannerStatus status = planner->solve(ob::timedPlannerTerminationCondition(req.maxTime));
        const double used = ompl::time::seconds(ompl::time::now() - t0);
        const ompl::machine::MemUsage_t mem1 = ompl::machine::getProcessMemoryUsage();
        RunProperties run;
        run["time REAL"] = fmt(used);
        run["memory REAL"] = fmt((mem1 > mem0 ? static_cast<double>(mem1 - mem0) : 0.0) / (1024.0 * 1024.0));
        run["status ENUM"] = std::to_string(static_cast<int>(ob::PlannerStatus::StatusType(status)));
        const bool solved = static_cast<bool>(status);
        run["solved BOOLEAN"] = solved ? "1" : "0";
        const ob::ProblemDefinitionPtr& pdef = gsetup_->getProblemDefinition();
        if (solved && pdef->hasSolution()) {
          run["approximate solution BOOLEAN"] = pdef->hasApproximateSolution() ? "1" : "0";
          run["solution difference REAL"] = fmt(pdef->getSolutionDifference());
          const auto* path = dynamic_cast<const ompl::geometric::PathGeometric*>(pdef->getSolutionPath().get());
          if (path != nullptr) {
            run["solution length REAL"] = fmt(path->length());
            run["solution smoothness REAL"] = fmt(path->smoothness());
            run["solution clearance REAL"] = fmt(path->clearance());
            run["solution segments INTEGER"] = std::to_string(path->getStateCount() - 1);
            run["correct solution BOOLEAN"] = path->check() ? "1" : "0";
          }
        }
        ob::PlannerData pd(si);
        planner->getPlannerData(pd);
        run["graph states INTEGER"] = std::to_string(pd.numVertices());
        run["graph motions INTEGER"] = std::to_string(pd.numEdges());
        for (const auto& [key, value] : pd.properties) run[key] = value;
        if (postRun_) postRun_(planner, run);
        pe.runs.push_back(run);
        pe.runsProgressData.emplace_back();
      }
      exp_.planners.push_back(std::move(pe));
    }
    exp_.totalDuration = ompl::time::seconds(ompl::time::now() - exp_.startTime);
  }

 private:
  RunProperties rejected_run() const {
    RunProperties run;
    for (const char* key : {"time REAL", "memory REAL", "checking time REAL"}) run[key] = "0";
    for (const char* key : {"solved BOOLEAN", "exact solution BOOLEAN", "certified correct BOOLEAN"}) run[key] = "0";
    for (const char* key : {"graph states INTEGER", "graph motions INTEGER", "state checks INTEGER",
                            "motion checks INTEGER", "collision checks INTEGER"})
      run[key] = "0";
    run["status ENUM"] = std::to_string(static_cast<int>(rejected_));
    return run;
  }

  std::string info_;
  ompl::base::PlannerStatus::StatusType rejected_;
};

int run(int argc, char** argv) {
  std::map<std::string, std::string> o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help") {
      std::fputs(kUsage, stdout);
      return 0;
    }
    static const std::vector<std::string> known = {"--scene", "--problems", "--row", "--method", "--motion",
                                                   "--planners", "--time", "--runs", "--seed", "--out-log",
                                                   "--out-runs", "--caps", "--problem-name"};
    if (a == "--self-collision") {
      o[a] = "1";
      continue;
    }
    if (std::find(known.begin(), known.end(), a) == known.end()) throw InputError(a + ": unknown option");
    if (i + 1 >= argc) throw InputError(a + ": needs a value");
    o[a] = argv[++i];
  }
  for (const char* req : {"--scene", "--problems", "--row", "--method", "--motion", "--planners", "--time", "--runs",
                          "--seed", "--out-log", "--out-runs"})
    if (!o.count(req)) throw InputError(std::string(req) + ": required\n" + kUsage);
  const std::size_t seed = integer(o["--seed"], "--seed", 1, 4294967295.0);
  ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed));  // before any OMPL random generator exists
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const double time_limit = number(o["--time"], "--time");
  if (!(time_limit > 0 && time_limit <= 3600)) throw InputError("--time: must be in (0, 3600] seconds");
  const std::size_t runs = integer(o["--runs"], "--runs", 1, 100000);
  const std::size_t row = integer(o["--row"], "--row", 1, 1e9);
  const CapModel caps = cap_model_from_string(o.count("--caps") ? o["--caps"] : "flat");
  const std::vector<std::string> planners = split(o["--planners"]);
  if (planners.empty()) throw InputError("--planners: give at least one");
  for (const std::string& p : planners) planning::require_planner_name(p);

  const Scene scene = load_scene(o["--scene"]);
  const std::string prefix = o["--problems"];
  const Arm start = row_of(prefix + ".start.csv", row, scene.arm, caps);
  const Arm goal = row_of(prefix + ".goal.csv", row, scene.arm, caps);
  const std::string problem =
      o.count("--problem-name") ? o["--problem-name"] : std::filesystem::path(prefix).filename().string() + ":" +
                                                             std::to_string(row);
  planning::PlanningChecks checks;
  checks.self_collision = o.count("--self-collision") > 0;
  auto ctx = planning::make_planning_context(scene, o["--method"], o["--motion"], caps, checks);
  const planning::PlanningContext::Endpoints ends = ctx->set_problem(start, goal);
  planning::PlanningContext& c = *ctx;
  const ompl::base::PlannerStatus::StatusType rejected =
      ends == planning::PlanningContext::Endpoints::start_rejected  ? ompl::base::PlannerStatus::INVALID_START
      : ends == planning::PlanningContext::Endpoints::goal_rejected ? ompl::base::PlannerStatus::INVALID_GOAL
                                                                    : ompl::base::PlannerStatus::UNKNOWN;
  if (rejected != ompl::base::PlannerStatus::UNKNOWN)
    std::fprintf(stderr, "bench_planning: %s rejects the %s (free by the exact reference): its runs are unsolved\n",
                 c.method_spec.c_str(), rejected == ompl::base::PlannerStatus::INVALID_START ? "start" : "goal");

  const std::string name = scene.name + " " + problem + " " + c.method_spec + " " + c.motion_spec;
  std::ostringstream info;
  info << "cdecom bench_planning: state space RealVectorStateSpace of dimension " << c.space->getDimension()
       << " (kappa, s, phi per section, the arm's ranges); validity checker " << c.method_spec << "; motion validator "
       << c.motion_spec << "; caps " << to_string(caps) << "; self_collision " << c.checks.self_collision_column()
       << "; scene " << scene.name << " (" << scene.object.triangles.size() << " triangles, " << scene.objects.size()
       << " objects)\n";
  CheckedBenchmark bench(*c.setup, name, info.str(), rejected);
  bench.addExperimentParameter("scene", "VARCHAR(255)", scene.name);
  bench.addExperimentParameter("problem", "VARCHAR(255)", problem);
  bench.addExperimentParameter("method", "VARCHAR(255)", c.method_spec);
  bench.addExperimentParameter("motion", "VARCHAR(255)", c.motion_spec);
  bench.addExperimentParameter("caps", "VARCHAR(255)", to_string(caps));
  bench.addExperimentParameter("self_collision", "VARCHAR(255)", c.checks.self_collision_column());
  for (const std::string& p : planners)
    bench.addPlanner(std::make_shared<planning::CountedPlanner>(planning::make_planner(p, c.setup->getSpaceInformation()),
                                                                c.counters));
  bench.setPostRunEvent([&c](const ompl::base::PlannerPtr& planner, ot::Benchmark::RunProperties& run) {
    // The counts of solve() alone (counted_planner.h); OMPL's path check and certification are not counted.
    const auto* counted = dynamic_cast<const planning::CountedPlanner*>(planner.get());
    if (counted == nullptr) throw std::runtime_error("bench_planning: a planner not wrapped in CountedPlanner");
    const planning::CheckCounters n = counted->solve_counters();
    run["state checks INTEGER"] = std::to_string(n.state_checks);
    run["motion checks INTEGER"] = std::to_string(n.motion_checks);
    run["collision checks INTEGER"] = std::to_string(n.state_checks + n.motion_checks);
    run["checking time REAL"] = fmt(n.seconds());
    const ompl::base::ProblemDefinitionPtr& pdef = planner->getProblemDefinition();
    const bool exact = pdef && pdef->hasExactSolution();
    run["exact solution BOOLEAN"] = exact ? "1" : "0";
    if (!exact) {
      run["certified correct BOOLEAN"] = "0";
      return;
    }
    const auto* path = dynamic_cast<const ompl::geometric::PathGeometric*>(pdef->getSolutionPath().get());
    if (path == nullptr) throw std::runtime_error("bench_planning: a solution that is not a geometric path");
    const planning::PathCertificate cert = c.certify(*path);
    run["certified correct BOOLEAN"] = cert.correct ? "1" : "0";
    run["colliding edges INTEGER"] = std::to_string(cert.colliding_edges);
    run["first colliding edge INTEGER"] = std::to_string(cert.first_colliding_edge);
    run["witness tau REAL"] = fmt(cert.witness_tau);
    run["path edges INTEGER"] = std::to_string(cert.edges);
    run["certification queries INTEGER"] = std::to_string(cert.queries);
    run["certification time REAL"] = fmt(cert.seconds);
  });
  ot::Benchmark::Request req(time_limit, 4096.0, static_cast<unsigned>(runs), 0.05, false, false, false);
  bench.benchmark(req);

  // The OMPL log, atomically (OMPL writes a file; we move it into place).
  const std::string log_path = o["--out-log"], tmp_log = log_path + ".tmp";
  if (!bench.saveResultsToFile(tmp_log.c_str())) throw InputError(log_path + ": cannot be written");
  std::filesystem::rename(tmp_log, log_path);

  std::ostringstream csv;
  csv << "scene,problem,method,motion,caps,self_collision,time_limit,seed,planner,run";
  for (const Extra& e : kOmpl) csv << ',' << e.column;
  for (const Extra& e : kExtra) csv << ',' << e.column;
  csv << '\n';
  const ot::Benchmark::CompleteExperiment& data = bench.getRecordedExperimentData();
  for (const ot::Benchmark::PlannerExperiment& pe : data.planners) {
    const std::string& pname = planners[static_cast<std::size_t>(&pe - data.planners.data())];
    for (std::size_t r = 0; r < pe.runs.size(); ++r) {
      const auto& run = pe.runs[r];
      csv << scene.name << ',' << problem << ',' << c.method_spec << ',' << c.motion_spec << ',' << to_string(caps)
          << ',' << c.checks.self_collision_column() << ',' << fmt(time_limit) << ',' << seed << ',' << pname << ','
          << r + 1;
      for (const Extra& e : kOmpl) {
        const std::string v = run.count(e.key) ? run.at(e.key) : "";
        csv << ',' << (e.column == "status" && !v.empty() ? status_name(v) : v);
      }
      for (const Extra& e : kExtra) csv << ',' << (run.count(e.key) ? run.at(e.key) : "");
      csv << '\n';
    }
  }
  write_file_atomically(o["--out-runs"], csv.str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const cdecom::InputError& e) {
    std::fprintf(stderr, "bench_planning: error: %s\n", e.what());
    return 2;
  }
}
