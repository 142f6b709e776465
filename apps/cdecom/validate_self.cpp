// cdecom validate --self-collision (motion-and-planning.md §4): the exact self query (core
// query/self_collision.h), the self versions of the methods in --methods (Method::self_collide;
// default: exact alone) and the self oracle on the same configurations. Writes, atomically, under
// --out-dir: validation-self-ARM-SET-CAPS.csv (one row per configuration, a verdict column per
// method) and -summary.{csv,md,meta.json} (one row per method, with its median time per query).
#include "validate_self.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "cdecom/error.h"
#include "cdecom/groundtruth/self_oracle.h"
#include "cdecom/io/arm_description.h"
#include "cdecom/io/random_configurations.h"
#include "cdecom/io/scene.h"
#include "cdecom/methods/method.h"
#include "cdecom/query/self_collision.h"

namespace cdecom::cli {

namespace {
std::string fmt(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}
}  // namespace

int validate_self(const Options& opts, CapModel caps, const ConfigurationSetSpec& spec, std::uint64_t seed,
                  int threads, double tolerance_rel, nlohmann::json provenance) {
  const std::vector<std::string> method_names = method_list(opts.get("--methods", "exact"));
  std::vector<std::unique_ptr<Method>> methods;
  for (const std::string& m : method_names) {
    methods.push_back(make_method(m, caps));  // InputError early
    if (!methods.back()->self_collide())
      throw InputError("--methods: '" + m + "' has no self-collision version (those that do: exact, fcl-capsules, "
                       "fcl-octree, fcl-mesh)");
  }
  if (opts.has("--scene") == opts.has("--arm"))
    throw InputError("validate --self-collision: give exactly one of --arm ARM.json or --scene (whose arm is used)");
  ArmDescription arm;
  std::string arm_name, arm_source;
  if (opts.has("--arm")) {
    arm_source = opts.get("--arm");
    arm = load_arm_description(arm_source);
  } else {
    const Scene scene = load_scene(opts.get("--scene-path"));
    arm = scene.arm, arm_source = scene.path;
  }
  arm_name = arm.name.empty() ? "arm" : arm.name;
  for (char& c : arm_name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_')) c = '_';
  double wmin = arm.sections.empty() ? 0 : arm.sections[0].radius;
  for (const auto& s : arm.sections) wmin = std::min(wmin, s.radius);

  using Clock = std::chrono::steady_clock;
  auto t0 = Clock::now();
  const std::vector<Arm> configs = spec.kind == ConfigurationSetSpec::Kind::random
                                       ? random_configurations(arm, spec.count, seed)
                                       : self_near_contact_configurations(arm, caps, spec.count, spec.band * wmin, seed);
  const double set_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  std::fprintf(stderr, "validate: self-collision, arm %s, set %s (%zu configurations), %s caps, %d threads\n",
               arm_name.c_str(), spec.name.c_str(), configs.size(), to_string(caps), threads);

  SelfOracleOptions oo;
  oo.tolerance_rel = tolerance_rel;
  oo.tolerance_abs = tolerance_rel / 100;
  std::vector<SelfOracleResult> truth(configs.size());
  t0 = Clock::now();
  parallel_for(configs.size(), threads, [&](std::size_t k) { truth[k] = self_oracle(configs[k], caps, oo); });
  const double oracle_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  std::fprintf(stderr, "validate: oracle %zu/%zu\n", configs.size(), configs.size());

  std::vector<SelfDistance> exact(configs.size());
  t0 = Clock::now();
  for (std::size_t k = 0; k < configs.size(); ++k) exact[k] = self_distance(configs[k], caps);
  const double exact_seconds = std::chrono::duration<double>(Clock::now() - t0).count();

  // Each method's self verdict per configuration, timed one query at a time (set_configuration
  // and self_collide: what a planner pays per state), one method after another on this thread.
  struct MethodRun {
    std::vector<std::uint8_t> hit;
    std::vector<double> seconds;
    double total = 0;
  };
  std::vector<MethodRun> runs(methods.size());
  for (std::size_t m = 0; m < methods.size(); ++m) {
    Method& method = *methods[m];
    method.prepare_arm(arm);
    MethodRun& run = runs[m];
    run.hit.resize(configs.size());
    run.seconds.resize(configs.size());
    for (std::size_t k = 0; k < configs.size(); ++k) {
      const auto q0 = Clock::now();
      method.set_configuration(configs[k]);
      run.hit[k] = *method.self_collide();
      run.seconds[k] = std::chrono::duration<double>(Clock::now() - q0).count();
      run.total += run.seconds[k];
    }
    std::fprintf(stderr, "validate: %s %zu/%zu\n", method_names[m].c_str(), configs.size(), configs.size());
  }

  std::ostringstream rows;
  rows << "config,oracle,oracle_lo,oracle_hi,oracle_round_hi,exact_collision,exact_clearance,exact_exact,section_a,"
          "section_b,outcome";
  for (const std::string& m : method_names)
    if (m != "exact") rows << "," << m;
  rows << "\n";
  struct Count {
    std::size_t agree = 0, fp = 0, fn = 0, conservative = 0;
  };
  std::vector<Count> counts(methods.size());
  std::size_t unresolved = 0, bracket_miss = 0, n_coll = 0, n_free = 0;
  for (std::size_t k = 0; k < configs.size(); ++k) {
    const SelfOracleResult& o = truth[k];
    const SelfDistance& s = exact[k];
    // outcome: the core's exact self query (the `exact_*` columns); counts: every method's verdict.
    std::string outcome = "unresolved";
    if (o.verdict == Verdict::unresolved) {
      ++unresolved;
    } else {
      const bool truth_hit = o.verdict == Verdict::collide;
      (truth_hit ? n_coll : n_free)++;
      const auto judge = [&](bool hit, bool may_be_conservative) {
        if (hit == truth_hit) return "agree";
        if (hit && may_be_conservative) return "conservative";  // the exact query, flat, at a cap
        return hit ? "false_positive" : "false_negative";
      };
      outcome = judge(s.collision, !s.exact);
      for (std::size_t m = 0; m < methods.size(); ++m) {
        const std::string out = judge(runs[m].hit[k] != 0, method_names[m] == "exact" && !s.exact);
        Count& c = counts[m];
        (out == "agree" ? c.agree : out == "conservative" ? c.conservative : out == "false_positive" ? c.fp : c.fn)++;
      }
    }
    // The kernel's round-capped clearance must lie in the certified round bracket.
    const double tol = 1e-12 + 1e-6 * std::abs(o.round_hi);
    if (std::isfinite(o.round_hi) && (s.clearance < o.lo - tol || s.clearance > o.round_hi + tol)) ++bracket_miss;
    rows << k + 1 << "," << to_string(o.verdict) << "," << fmt(o.lo) << "," << fmt(o.hi) << "," << fmt(o.round_hi)
         << "," << (s.collision ? 1 : 0) << "," << fmt(s.clearance) << "," << (s.exact ? 1 : 0) << "," << s.section_a + 1
         << "," << s.section_b + 1 << "," << outcome;
    for (std::size_t m = 0; m < methods.size(); ++m)
      if (method_names[m] != "exact") rows << "," << int(runs[m].hit[k]);
    rows << "\n";
  }
  std::ostringstream csv, md;
  csv << "method,configs,oracle_collide,oracle_free,unresolved,agree,false_positives,false_negatives,"
         "conservative_flat,bracket_misses,seconds,median_us\n";
  md << "| method | agree | FP | FN | conservative (flat, at a cap) | unresolved | clearance outside bracket | median µs |\n"
        "|---|---:|---:|---:|---:|---:|---:|---:|\n";
  nlohmann::json meta_methods = nlohmann::json::array();
  for (std::size_t m = 0; m < methods.size(); ++m) {
    std::vector<double> t = runs[m].seconds;
    double median = 0;
    if (!t.empty()) {
      std::nth_element(t.begin(), t.begin() + t.size() / 2, t.end());
      median = t[t.size() / 2];
    }
    const Count& c = counts[m];
    const std::string misses = method_names[m] == "exact" ? std::to_string(bracket_miss) : "";
    csv << method_names[m] << "," << configs.size() << "," << n_coll << "," << n_free << "," << unresolved << ","
        << c.agree << "," << c.fp << "," << c.fn << "," << c.conservative << "," << misses << "," << fmt(runs[m].total)
        << "," << fmt(median * 1e6) << "\n";
    char us[32];
    std::snprintf(us, sizeof us, "%.3g", median * 1e6);
    md << "| " << method_names[m] << " | " << c.agree << " | " << c.fp << " | " << c.fn << " | " << c.conservative
       << " | " << unresolved << " | " << (misses.empty() ? "-" : misses) << " | " << us << " |\n";
    meta_methods.push_back({{"name", method_names[m]}, {"seconds", runs[m].total}});
  }
  provenance["table"] = "validation-self";
  provenance["arm"] = arm_name;
  provenance["arm_source"] = arm_source;
  provenance["caps"] = to_string(caps);
  provenance["set"] = spec.name;
  provenance["seed"] = seed;
  provenance["configs"] = configs.size();
  provenance["threads"] = threads;
  provenance["rule"] = "README 'Self-collision' (core/include/cdecom/query/self_collision.h)";
  provenance["oracle"] = {{"h", oo.h}, {"tolerance_abs", oo.tolerance_abs}, {"tolerance_rel", oo.tolerance_rel},
                          {"max_items", oo.max_items}};
  provenance["set_seconds"] = set_seconds;
  provenance["oracle_seconds"] = oracle_seconds;
  provenance["exact_seconds"] = exact_seconds;
  provenance["methods"] = meta_methods;
  provenance["timing"] = "median of set_configuration + self_collide per configuration, one method after another";
  write_validation_run(opts.get("--out-dir", "results/validation"),
                       "validation-self-" + arm_name + "-" + spec.name + "-" + to_string(caps), rows.str(), csv.str(),
                       md.str(), provenance);
  return 0;
}

}  // namespace cdecom::cli
