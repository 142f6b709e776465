// Motion checks against the motion ground truth (issue 10 item 6; motion-and-planning.md §1, §3):
// certified beside discrete exact at R ∈ {0.05, 0.01, 0.002} and beside approximate methods at
// R = 0.01 (OMPL's default). Per (scene, motion set, caps, method): collisions missed and false
// alarms against groundtruth/motion_oracle.h (its unresolved motions excluded and counted), time
// per motion (median, quartiles; single-shot: every motion is new) and queries per motion.
//   bench_motion --profile smoke|default|full|validation [--only SCENE/CAPS] [--threads T] --out FILE.json
// Progress on stderr; the JSON is written atomically. `validation` is the full-size check
// of the certified test (≥ 10,000 random and ≥ 1,000 thin motions per scene, both cap models) with
// discrete:0.01 beside it; scripts/run_motion_validation.py runs it one (scene, caps) unit per file
// and resumes. T threads compute the ground truth (the methods are timed on one thread).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include "cdecom/error.h"
#include "cdecom/groundtruth/configuration_sets.h"
#include "cdecom/groundtruth/motion_oracle.h"
#include "cdecom/groundtruth/motion_sets.h"
#include "cdecom/io/atomic_file.h"
#include "cdecom/io/scene.h"
#include "cdecom/methods/motion_method.h"
#include "cdecom/mesh/topology.h"
#include "harness.h"

using namespace cdecom;

namespace {

struct MotionProfile {
  std::string name;
  std::size_t random_short = 0, random_long = 0, thin = 0, grazing = 0;
  std::vector<std::string> scenes, random_scenes;
  std::vector<CapModel> caps;
  std::vector<std::string> methods;
};

MotionProfile motion_profile(const std::string& name) {
  // Approximate methods at OMPL's default R = 0.01, each in its best correct mode (refit where the
  // library refits correctly); the rebuild-per-state FCL mesh (seconds per motion) only in full.
  std::vector<std::string> methods = {"certified",
                                      "discrete:0.05",
                                      "discrete:0.01",
                                      "discrete:0.002",
                                      "discrete:0.01:fcl-capsules:16",
                                      "discrete:0.01:bullet-gimpact:2000:refit"};
  std::vector<std::string> full_methods = methods;
  full_methods.push_back("discrete:0.01:ode-opcode:2000:refit");
  full_methods.push_back("discrete:0.01:fcl-mesh:2000");
  if (name == "smoke") return {name, 4, 2, 2, 2, {"plate"}, {"plate"}, {CapModel::flat}, {"certified", "discrete:0.05"}};
  if (name == "default")
    return {name, 40, 10, 15, 6, {"teapot", "plate", "wire"}, {"teapot"}, {CapModel::flat}, methods};
  if (name == "full")
    return {name, 10000, 1000, 1000, 100, {"teapot", "bunny", "plate", "wire"}, {"teapot", "bunny", "plate", "wire"},
            {CapModel::flat, CapModel::round}, full_methods};
  if (name == "validation")
    return {name, 10000, 1000, 1000, 100, {"teapot", "bunny", "plate", "wire"}, {"teapot", "bunny", "plate", "wire"},
            {CapModel::flat, CapModel::round}, {"certified", "discrete:0.01"}};
  throw InputError("--profile '" + name + "': unknown (smoke, default, full, validation)");
}

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

}  // namespace

int main(int argc, char** argv) try {
  std::string profile_name = "default", out_path, only;
  int threads = 1;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--profile") && i + 1 < argc) profile_name = argv[++i];
    else if (!std::strcmp(argv[i], "--out") && i + 1 < argc) out_path = argv[++i];
    else if (!std::strcmp(argv[i], "--only") && i + 1 < argc) only = argv[++i];
    else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc) threads = std::atoi(argv[++i]);
    else throw InputError(std::string("bench_motion: unknown argument '") + argv[i] +
                          "' (--profile smoke|default|full|validation [--only SCENE/CAPS] [--threads T] --out FILE.json)");
  }
  if (out_path.empty()) throw InputError("bench_motion: --out FILE.json is required");
  if (threads < 1) throw InputError("bench_motion: --threads needs a number >= 1");
  MotionProfile P = motion_profile(profile_name);
  if (!only.empty()) {  // one (scene, caps) unit of the profile
    const auto slash = only.find('/');
    const std::string scene = only.substr(0, slash), caps = slash == std::string::npos ? "" : only.substr(slash + 1);
    if (std::find(P.scenes.begin(), P.scenes.end(), scene) == P.scenes.end() ||
        std::find(P.caps.begin(), P.caps.end(), cap_model_from_string(caps)) == P.caps.end())
      throw InputError("bench_motion: --only '" + only + "' is not a SCENE/CAPS unit of profile " + P.name);
    P.scenes = {scene};
    P.caps = {cap_model_from_string(caps)};
  }
  using Clock = std::chrono::steady_clock;
  std::ostringstream json;
  json << "{\n  \"profile\": \"" << P.name << "\",\n  \"only\": \"" << only << "\",\n  \"truth_threads\": " << threads
       << ",\n  \"rows\": [";
  bool first_row = true;
  for (const std::string& scene_name : P.scenes) {
    const Scene& scene = harness::scene(scene_name);
    const bool closed = analyze_topology(scene.object).closed();
    const Oracle oracle(scene.object, closed);
    const ExactObject exact = prepare_object(scene.object);
    for (CapModel caps : P.caps) {
      std::map<std::string, std::vector<Motion>> sets;
      const bool random_here = std::find(P.random_scenes.begin(), P.random_scenes.end(), scene_name) != P.random_scenes.end();
      if (random_here) {
        sets["random-short"] = random_motions(scene.arm, P.random_short, 2026, 0.2);
        sets["random-long"] = random_motions(scene.arm, P.random_long, 2027, 1.0);
      }
      // Thin and grazing sets are searched for (exact motion checks on candidates): minutes at full size.
      std::fprintf(stderr, "bench_motion: %s/%s: finding %zu thin and %zu grazing motions\n", scene_name.c_str(),
                   to_string(caps), P.thin, P.grazing);
      // The bunny yields about 1.5 thin motions per 1,000 candidates: the budget leaves room for it.
      sets["thin"] = thin_motions(scene.arm, exact, caps, P.thin, 2028, 2000 * P.thin + 400);
      sets["grazing"] = grazing_motions(scene.arm, exact, caps, P.grazing, 2029);
      for (const auto& [set_name, motions] : sets) {
        std::fprintf(stderr, "bench_motion: %s/%s/%s: ground truth for %zu motions\n", scene_name.c_str(),
                     set_name.c_str(), to_string(caps), motions.size());
        std::vector<MotionOracleResult> truth(motions.size());
        std::atomic<std::size_t> done{0};
        std::mutex progress;
        auto last = Clock::now();
        parallel_for(motions.size(), threads, [&](std::size_t k) {
          truth[k] = evaluate_motion(oracle, motions[k].first, motions[k].second, caps);
          const std::size_t n = ++done;
          std::lock_guard<std::mutex> lock(progress);
          if (std::chrono::duration<double>(Clock::now() - last).count() > 5) {
            last = Clock::now();
            std::fprintf(stderr, "bench_motion:   %zu/%zu\n", n, motions.size());
          }
        });
        std::size_t t_collide = 0, t_free = 0, t_unres = 0;
        for (const auto& t : truth)
          (t.verdict == Verdict::collide ? t_collide : t.verdict == Verdict::free ? t_free : t_unres)++;
        for (const std::string& mname : P.methods) {
          std::unique_ptr<MotionMethod> method = make_motion_method(mname, caps);
          method->prepare_arm(scene.arm);
          method->prepare(scene.object);
          std::vector<double> us, queries;
          std::size_t missed = 0, false_alarms = 0, false_alarms_graze = 0, collisions = 0, exhausted = 0;
          for (std::size_t k = 0; k < motions.size(); ++k) {
            const auto t0 = Clock::now();
            const MotionVerdict v = method->check(motions[k].first, motions[k].second);
            us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count());
            queries.push_back(static_cast<double>(v.queries));
            collisions += v.collision;
            exhausted += v.exhausted;
            if (truth[k].verdict == Verdict::collide && !v.collision) ++missed;
            if (truth[k].verdict == Verdict::free && v.collision) {
              ++false_alarms;
              // The exact contact tolerance is 1e-12·L; a clearance that small counts as contact.
              if (truth[k].least_hi <= 1e-9) ++false_alarms_graze;
            }
          }
          json << (first_row ? "\n" : ",\n") << "    {\"scene\": \"" << scene_name << "\", \"set\": \"" << set_name
               << "\", \"caps\": \"" << to_string(caps) << "\", \"method\": \"" << mname
               << "\", \"motions\": " << motions.size() << ", \"truth_collide\": " << t_collide
               << ", \"truth_free\": " << t_free << ", \"truth_unresolved\": " << t_unres
               << ", \"collisions\": " << collisions << ", \"missed\": " << missed
               << ", \"false_alarms\": " << false_alarms << ", \"false_alarms_near_contact\": " << false_alarms_graze
               << ", \"exhausted\": " << exhausted << ", \"median_us\": " << num(harness::percentile(us, 0.5))
               << ", \"q1_us\": " << num(harness::percentile(us, 0.25)) << ", \"q3_us\": "
               << num(harness::percentile(us, 0.75)) << ", \"median_queries\": "
               << num(harness::percentile(queries, 0.5)) << ", \"mean_queries\": " << num(harness::mean(queries))
               << "}";
          first_row = false;
          std::fprintf(stderr, "bench_motion:   %-36s missed %zu false %zu median %.1f us\n", mname.c_str(), missed,
                       false_alarms, harness::percentile(us, 0.5));
        }
      }
    }
  }
  json << "\n  ]\n}\n";
  write_file_atomically(out_path, json.str());
  return 0;
} catch (const InputError& e) {
  std::fprintf(stderr, "bench_motion: error: %s\n", e.what());
  return 2;
}
