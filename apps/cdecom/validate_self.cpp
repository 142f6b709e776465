// cdecom validate --self-collision (motion-and-planning.md §4): the exact self query (core
// query/self_collision.h) and the self oracle on the same configurations. Writes, atomically,
// under --out-dir: validation-self-ARM-SET-CAPS.csv (one row per configuration) and
// -summary.{csv,md,meta.json}. Only the exact method has a self query (the baselines' versions
// are not implemented), so --methods is optional and, if given, must be "exact".
#include "validate_self.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include "cdecom/error.h"
#include "cdecom/groundtruth/self_oracle.h"
#include "cdecom/io/arm_description.h"
#include "cdecom/io/random_configurations.h"
#include "cdecom/io/scene.h"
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
  if (opts.has("--methods") && opts.get("--methods") != "exact")
    throw InputError("--methods '" + opts.get("--methods") +
                     "': with --self-collision only 'exact' has a self query (the baselines' versions are not implemented)");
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
  std::size_t done = 0;
  auto last = Clock::now();
  parallel_for(configs.size(), threads, [&](std::size_t k) { truth[k] = self_oracle(configs[k], caps, oo); });
  (void)done, (void)last;
  const double oracle_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  std::fprintf(stderr, "validate: oracle %zu/%zu\n", configs.size(), configs.size());

  std::vector<SelfDistance> exact(configs.size());
  t0 = Clock::now();
  for (std::size_t k = 0; k < configs.size(); ++k) exact[k] = self_distance(configs[k], caps);
  const double exact_seconds = std::chrono::duration<double>(Clock::now() - t0).count();

  std::ostringstream rows;
  rows << "config,oracle,oracle_lo,oracle_hi,oracle_round_hi,exact_collision,exact_clearance,exact_exact,section_a,"
          "section_b,outcome\n";
  std::size_t agree = 0, fp = 0, fn = 0, unresolved = 0, conservative = 0, bracket_miss = 0, n_coll = 0, n_free = 0;
  for (std::size_t k = 0; k < configs.size(); ++k) {
    const SelfOracleResult& o = truth[k];
    const SelfDistance& s = exact[k];
    std::string outcome;
    if (o.verdict == Verdict::unresolved) {
      ++unresolved;
      outcome = "unresolved";
    } else {
      const bool truth_hit = o.verdict == Verdict::collide;
      (truth_hit ? n_coll : n_free)++;
      if (s.collision == truth_hit) ++agree, outcome = "agree";
      else if (s.collision && !s.exact) ++conservative, outcome = "conservative";  // flat, at a cap
      else if (s.collision) ++fp, outcome = "false_positive";
      else ++fn, outcome = "false_negative";
    }
    // The kernel's round-capped clearance must lie in the certified round bracket.
    const double tol = 1e-12 + 1e-6 * std::abs(o.round_hi);
    if (std::isfinite(o.round_hi) && (s.clearance < o.lo - tol || s.clearance > o.round_hi + tol)) ++bracket_miss;
    rows << k + 1 << "," << to_string(o.verdict) << "," << fmt(o.lo) << "," << fmt(o.hi) << "," << fmt(o.round_hi)
         << "," << (s.collision ? 1 : 0) << "," << fmt(s.clearance) << "," << (s.exact ? 1 : 0) << "," << s.section_a + 1
         << "," << s.section_b + 1 << "," << outcome << "\n";
  }
  std::ostringstream csv, md;
  csv << "method,configs,oracle_collide,oracle_free,unresolved,agree,false_positives,false_negatives,"
         "conservative_flat,bracket_misses,seconds\n";
  csv << "exact," << configs.size() << "," << n_coll << "," << n_free << "," << unresolved << "," << agree << "," << fp
      << "," << fn << "," << conservative << "," << bracket_miss << "," << fmt(exact_seconds) << "\n";
  md << "| method | agree | FP | FN | conservative (flat, at a cap) | unresolved | clearance outside bracket |\n"
        "|---|---:|---:|---:|---:|---:|---:|\n"
     << "| exact | " << agree << " | " << fp << " | " << fn << " | " << conservative << " | " << unresolved << " | "
     << bracket_miss << " |\n";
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
  write_validation_run(opts.get("--out-dir", "results/validation"),
                       "validation-self-" + arm_name + "-" + spec.name + "-" + to_string(caps), rows.str(), csv.str(),
                       md.str(), provenance);
  return 0;
}

}  // namespace cdecom::cli
