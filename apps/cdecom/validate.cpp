// cdecom validate: every method against the dense ground-truth oracle (design note §5) on the same
// configurations. Writes, atomically, under --out-dir (default results/validation):
//   validation-SCENE-SET-CAPS.csv          one row per configuration
//   validation-SCENE-SET-CAPS-summary.csv  one row per method (agree, FP, FN, unresolved, errors)
//   validation-SCENE-SET-CAPS-summary.md   the same for reading
//   validation-SCENE-SET-CAPS-summary.meta.json  provenance (architecture.md "Results")
#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cdecom/error.h"
#include "cdecom/groundtruth/configuration_sets.h"
#include "cdecom/groundtruth/oracle.h"
#include "cdecom/io/atomic_file.h"
#include "cdecom/io/scene.h"
#include "cdecom/methods/method.h"
#include "commands.h"
#include "options.h"
#include "validate_self.h"

namespace cdecom::cli {

std::vector<std::string> method_list(const std::string& names) {
  std::vector<std::string> out;
  std::stringstream ss(names);
  for (std::string m; std::getline(ss, m, ',');) {
    if (m.empty()) throw InputError("--methods: empty method name in '" + names + "'");
    if (std::find(out.begin(), out.end(), m) != out.end()) throw InputError("--methods: '" + m + "' given twice");
    out.push_back(m);
  }
  return out;
}

namespace {

const char* kUsage = R"(Usage:
  cdecom validate --scene NAME|SCENE.json --set random:N|near:N:BAND --methods M1,M2,...
                  [--caps flat|round] [--seed S] [--threads T] [--tolerance T] [--out-dir DIR]
  cdecom validate --self-collision --arm ARM.json|--scene NAME --set random:N|near:N:BAND
                  [--methods exact] [--caps flat|round] [--seed S] [--threads T] [--out-dir DIR]
Runs each method (exact, paper, fcl-mesh:N, ...) and the certified ground-truth oracle on the same
configurations. NAME resolves to datasets/scenes/NAME.json of the source tree. near:N:BAND gives N
configurations whose certified clearance lies within BAND x (smallest tube radius) of contact,
half just free and half just colliding. Writes per-configuration and summary tables (CSV, Markdown,
.meta.json) named validation-SCENE-SET-CAPS* under DIR (default results/validation).
--tolerance (default 1e-5): the oracle refines each certified distance bracket to a width of
T x separation + T/100 x scene scale (verdicts are certified regardless).
)";

std::string fmt(double v) {
  if (std::isnan(v)) return "";
  char b[64];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}
std::string fmt_short(double v) {
  if (std::isnan(v)) return "–";
  char b[64];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

std::string run_capture(const std::string& cmd) {
  std::string out;
  if (FILE* p = popen((cmd + " 2>/dev/null").c_str(), "r")) {
    char buf[256];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    if (pclose(p) != 0) return "";
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

// The 1-minute load average (how busy the machine was when the timings began), or -1.
double load_average() {
  std::ifstream in("/proc/loadavg");
  double one = -1;
  in >> one;
  return in ? one : -1.0;
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char b[32];
  std::strftime(b, sizeof b, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return b;
}

std::string resolve_scene(const std::string& arg) {
  if (arg.find('/') != std::string::npos || (arg.size() > 5 && arg.substr(arg.size() - 5) == ".json")) return arg;
  for (char c : arg)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_'))
      throw InputError("--scene '" + arg + "': not a scene name (letters, digits, - and _) nor a path");
  const std::string path = std::string(CDECOM_SCENE_DIR) + "/" + arg + ".json";
  if (!std::filesystem::exists(path)) throw InputError("--scene '" + arg + "': no scene file " + path);
  return path;
}

struct MethodRun {
  std::string name;
  std::vector<char> collide;
  std::vector<double> distance;  // NaN where the method has none
  double seconds = 0;
};

class Progress {
 public:
  Progress(std::string what, std::size_t total) : what_(std::move(what)), total_(total) {}
  void tick() {
    const std::size_t done = ++done_;
    const auto now = std::chrono::steady_clock::now();
    std::lock_guard<std::mutex> lock(m_);
    if (done == total_ || std::chrono::duration<double>(now - last_).count() > 2.0) {
      last_ = now;
      std::fprintf(stderr, "validate: %s %zu/%zu\n", what_.c_str(), done, total_);
    }
  }

 private:
  std::string what_;
  std::size_t total_;
  std::atomic<std::size_t> done_{0};
  std::mutex m_;
  std::chrono::steady_clock::time_point last_ = std::chrono::steady_clock::now();
};

}  // namespace

int validate(int argc, char** argv) {
  for (int i = 2; i < argc; ++i)
    if (std::string(argv[i]) == "--help" || std::string(argv[i]) == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    }
  const double load_at_start = load_average();
  const Options opts = parse_options(argc, argv, 2,
                                     {"--scene", "--set", "--methods", "--caps", "--seed", "--threads", "--tolerance", "--out-dir",
                                      "--arm"},
                                     {"--self-collision"});
  if (!opts.positional.empty())
    throw InputError("validate: unexpected argument '" + opts.positional[0] + "' (see --help)");
  const CapModel caps = cap_model_from_string(opts.get("--caps", "flat"));
  const ConfigurationSetSpec spec = parse_configuration_set(opts.require("--set"));
  const double seed_value = parse_double(opts.get("--seed", "2012"), "--seed");
  if (!(seed_value >= 0 && seed_value < 9.007199254740992e15 && seed_value == std::floor(seed_value)))
    throw InputError("--seed: must be a non-negative integer");
  const auto seed = static_cast<std::uint64_t>(seed_value);
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const double threads_value = parse_double(opts.get("--threads", std::to_string(hw)), "--threads");
  if (!(threads_value >= 1 && threads_value <= 1024 && threads_value == std::floor(threads_value)))
    throw InputError("--threads: must be an integer from 1 to 1024");
  const int threads = static_cast<int>(threads_value);
  OracleOptions oracle_options;
  oracle_options.tolerance_rel = parse_double(opts.get("--tolerance", "1e-5"), "--tolerance");
  if (!(oracle_options.tolerance_rel >= 1e-12 && oracle_options.tolerance_rel <= 0.1))
    throw InputError("--tolerance: must be a number from 1e-12 to 0.1");
  oracle_options.tolerance_abs = oracle_options.tolerance_rel / 100;
  if (opts.has("--self-collision")) {
    Options self_opts = opts;
    if (opts.has("--scene")) self_opts.values["--scene-path"] = resolve_scene(opts.get("--scene"));
    const std::string git = run_capture("git -C '" + std::string(CDECOM_SOURCE_DIR) + "' rev-parse HEAD");
    const std::string dirty =
        git.empty() ? "" : run_capture("git -C '" + std::string(CDECOM_SOURCE_DIR) +
                                       "' status --porcelain -- . ':(exclude)results' ':(exclude)paper/cdecom.pdf'");
    const nlohmann::json provenance = {{"git_revision", git.empty() ? "unknown" : git},
                                       {"git_dirty", !dirty.empty()},
                                       {"load_average_at_start", load_at_start},
                                       {"date", utc_now()},
                                       {"cpu", cpu_model()},
                                       {"cores", hw},
                                       {"compiler", __VERSION__}};
    return validate_self(self_opts, caps, spec, seed, threads, oracle_options.tolerance_rel, provenance);
  }
  if (opts.has("--arm")) throw InputError("validate: --arm is only for --self-collision (otherwise the scene's arm)");
  const std::vector<std::string> method_names = method_list(opts.require("--methods"));
  std::vector<std::unique_ptr<Method>> methods;
  for (const std::string& m : method_names) methods.push_back(make_method(m, caps));  // InputError early
  const std::string out_dir = opts.get("--out-dir", "results/validation");
  const Scene scene = load_scene(resolve_scene(opts.require("--scene")));

  using Clock = std::chrono::steady_clock;
  const Oracle oracle(scene.object, scene.closed);
  auto t0 = Clock::now();
  std::fprintf(stderr, "validate: %s, %zu triangles (%s), set %s, %s caps, %d threads\n", scene.name.c_str(),
               scene.object.triangles.size(), scene.closed ? "closed" : "open", spec.name.c_str(), to_string(caps),
               threads);
  NearContactStats near_stats;
  const std::vector<Arm> configs = make_configuration_set(spec, oracle, scene.arm, caps, seed, threads, &near_stats);
  const double set_seconds = std::chrono::duration<double>(Clock::now() - t0).count();

  // The oracle, in parallel; results by index, so identical to a serial run.
  std::vector<OracleResult> truth(configs.size());
  t0 = Clock::now();
  {
    Progress progress("oracle", configs.size());
    parallel_for(configs.size(), threads, [&](std::size_t k) {
      truth[k] = oracle.evaluate(configs[k], caps, oracle_options);
      progress.tick();
    });
  }
  const double oracle_seconds = std::chrono::duration<double>(Clock::now() - t0).count();

  std::vector<MethodRun> runs;
  for (auto& method : methods) {
    MethodRun run;
    run.name = method->name();
    method->prepare_arm(scene.arm);
    method->prepare(scene.object);
    Progress progress(run.name, configs.size());
    t0 = Clock::now();
    for (const Arm& a : configs) {
      method->set_configuration(a);
      run.collide.push_back(method->collide() ? 1 : 0);
      const std::optional<double> d = method->distance();
      run.distance.push_back(d ? *d : std::nan(""));
      progress.tick();
    }
    run.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    runs.push_back(std::move(run));
  }

  // Per-configuration table.
  std::ostringstream rows;
  rows << "config,oracle,lo,hi,contained,samples";
  for (const MethodRun& r : runs) rows << "," << r.name << ".collision," << r.name << ".distance";
  rows << "\n";
  for (std::size_t k = 0; k < configs.size(); ++k) {
    const OracleResult& t = truth[k];
    rows << k + 1 << "," << to_string(t.verdict) << "," << fmt(t.lo) << "," << fmt(t.hi) << ","
         << (t.contained ? 1 : 0) << "," << t.samples;
    for (const MethodRun& r : runs) rows << "," << int(r.collide[k]) << "," << fmt(r.distance[k]);
    rows << "\n";
  }

  // Summary: a method's distance error is its distance's gap to the certified bracket (0 inside).
  std::size_t n_coll = 0, n_free = 0, n_unres = 0;
  for (const OracleResult& t : truth)
    (t.verdict == Verdict::collide ? n_coll : t.verdict == Verdict::free ? n_free : n_unres)++;
  std::ostringstream csv, md;
  csv << "method,configs,oracle_collide,oracle_free,oracle_unresolved,agree,false_positive,false_negative,"
         "false_negative_rate,false_positive_rate,distance_configs,max_distance_error,median_distance_error,seconds\n";
  md << "# Validation: " << scene.name << ", " << spec.name << ", " << to_string(caps) << " caps\n\n"
     << configs.size() << " configurations; oracle: " << n_coll << " collide, " << n_free << " free, " << n_unres
     << " unresolved. FN rate = false negatives / oracle collisions; FP rate = false positives / oracle free.\n"
     << "Distance error = distance from the method's distance to the oracle's certified bracket.\n\n"
     << "| method | agree | false positive | false negative | unresolved | FN rate | FP rate | max dist. error | "
        "median dist. error |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  nlohmann::json meta_methods = nlohmann::json::array();
  for (const MethodRun& r : runs) {
    std::size_t agree = 0, fp = 0, fn = 0;
    std::vector<double> errors;
    for (std::size_t k = 0; k < configs.size(); ++k) {
      const OracleResult& t = truth[k];
      if (t.verdict == Verdict::collide) (r.collide[k] ? agree : fn)++;
      if (t.verdict == Verdict::free) (r.collide[k] ? fp : agree)++;
      if (!std::isnan(r.distance[k])) errors.push_back(std::max({0.0, t.lo - r.distance[k], r.distance[k] - t.hi}));
    }
    double max_err = std::nan(""), med_err = std::nan("");
    if (!errors.empty()) {
      std::sort(errors.begin(), errors.end());
      max_err = errors.back();
      med_err = errors.size() % 2 ? errors[errors.size() / 2]
                                  : (errors[errors.size() / 2 - 1] + errors[errors.size() / 2]) / 2;
    }
    const double fn_rate = n_coll ? double(fn) / n_coll : std::nan(""), fp_rate = n_free ? double(fp) / n_free : std::nan("");
    csv << r.name << "," << configs.size() << "," << n_coll << "," << n_free << "," << n_unres << "," << agree << ","
        << fp << "," << fn << "," << fmt(fn_rate) << "," << fmt(fp_rate) << "," << errors.size() << "," << fmt(max_err)
        << "," << fmt(med_err) << "," << fmt(r.seconds) << "\n";
    md << "| " << r.name << " | " << agree << " | " << fp << " | " << fn << " | " << n_unres << " | "
       << fmt_short(100 * fn_rate) << " % | " << fmt_short(100 * fp_rate) << " % | " << fmt_short(max_err) << " | "
       << fmt_short(med_err) << " |\n";
    meta_methods.push_back({{"name", r.name}, {"seconds", r.seconds}});
  }

  const std::string git = run_capture("git -C '" + std::string(CDECOM_SOURCE_DIR) + "' rev-parse HEAD");
  const std::string dirty =
      git.empty() ? "" : run_capture("git -C '" + std::string(CDECOM_SOURCE_DIR) +
                                 "' status --porcelain -- . ':(exclude)results' ':(exclude)paper/cdecom.pdf'");
  nlohmann::json meta = {
      {"table", "validation"},
      {"git_revision", git.empty() ? "unknown" : git},
      {"git_dirty", !dirty.empty()},
      {"allow_dirty", std::getenv("CDECOM_ALLOW_DIRTY") && std::string(std::getenv("CDECOM_ALLOW_DIRTY")) == "1"},
      {"load_average_at_start", load_at_start},
      {"date", utc_now()},
      {"cpu", cpu_model()},
      {"cores", hw},
      {"threads", threads},
      {"compiler", __VERSION__},
      {"cgal_version", CDECOM_CGAL_VERSION},
      {"scene", scene.name},
      {"scene_file", scene.path},
      {"object", scene.object_source},
      {"object_triangles", scene.object.triangles.size()},
      {"object_closed", scene.closed},
      {"caps", to_string(caps)},
      {"set", spec.name},
      {"seed", seed},
      {"configs", configs.size()},
      {"near_contact_candidates", near_stats.candidates},
      {"near_contact_rejected", near_stats.rejected},
      {"oracle", {{"h", oracle_options.h}, {"h_min", oracle_options.h_min},
                  {"tolerance_abs", oracle_options.tolerance_abs}, {"tolerance_rel", oracle_options.tolerance_rel},
                  {"max_samples", oracle_options.max_samples}, {"units", "h, h_min, tolerance_abs relative to L"}}},
      {"set_seconds", set_seconds},
      {"oracle_seconds", oracle_seconds},
      {"methods", meta_methods}};

  write_validation_run(out_dir, "validation-" + scene.name + "-" + spec.name + "-" + to_string(caps), rows.str(),
                       csv.str(), md.str(), meta);
  return 0;
}

void write_validation_run(const std::string& out_dir, const std::string& stem_name, const std::string& rows,
                          const std::string& summary_csv, const std::string& summary_md, const nlohmann::json& meta) {
  std::filesystem::create_directories(out_dir);
  const std::string stem = out_dir + "/" + stem_name;
  write_file_atomically(stem + ".csv", rows);
  write_file_atomically(stem + "-summary.csv", summary_csv);
  write_file_atomically(stem + "-summary.md", summary_md);
  write_file_atomically(stem + "-summary.meta.json", meta.dump(2) + "\n");
  std::fputs(summary_md.c_str(), stdout);
}

}  // namespace cdecom::cli
