// Google Benchmark timings and accuracy of every method on the same configurations
// (architecture.md "Benchmark protocol"). One benchmark per point:
//   Paper/<table>/<scene>/<method>/config<k>   Tables II and III: the paper's Fig. 8 configurations
//   Random100/teapot/<method>                  Table IV: 100 random configurations
//   Sweep/<scene>/<method>                     resolution sweeps: time and accuracy per N or K
//   SweepRound/<scene>/<method>                the same for exact and capsules against round caps
//   Object/<object>/exact                      object-resolution sweep of the exact method
// Every iteration is single-shot: set_configuration (kinematics or tessellation + BVH build) and
// the FIRST query after it; the reported (manual) time is that single-shot time. Counters give
// medians and quartiles of build, first query, single-shot, warm (the same query repeated on the
// unchanged model) and, where a method has one, single-shot distance (a fresh build + distance).
// Accuracy counters compare each verdict with the reference: the certified CGAL oracle
// (groundtruth/, decision mode), falling back to `exact` where the oracle leaves a configuration
// unresolved (counted in ref_unresolved); distance errors are against exact's distance.
//
// Extra flags (before Google Benchmark's own): --profile smoke|default|full, --shard I/N
// (register only points with index % N == I), --list (print the points and exit).
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "cdecom/error.h"
#include "cdecom/groundtruth/configuration_sets.h"
#include "cdecom/groundtruth/oracle.h"
#include "cdecom/io/mesh_loader.h"
#include "cdecom/io/random_configurations.h"
#include "cdecom/mesh/procedural.h"
#include "cdecom/mesh/topology.h"
#include "cdecom/methods/arm_tessellation.h"
#include "cdecom/methods/method.h"
#include "cdecom/query/arm_mesh.h"
#include "decimate.h"
#include "harness.h"

using namespace cdecom;
using namespace cdecom::harness;
using Clock = std::chrono::steady_clock;

namespace {

Profile g_profile;
constexpr std::uint64_t kSweepSeed = 2012;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

struct Samples {
  std::vector<double> build, query, single, warm, dist_single;
};

void put_stats(benchmark::State& state, const std::string& key, const std::vector<double>& v) {
  if (v.empty()) return;
  state.counters[key + "_us_median"] = 1e6 * percentile(v, 0.5);
  state.counters[key + "_us_p25"] = 1e6 * percentile(v, 0.25);
  state.counters[key + "_us_p75"] = 1e6 * percentile(v, 0.75);
  state.counters[key + "_us_mean"] = 1e6 * mean(v);
}

void put_samples(benchmark::State& state, const Samples& s) {
  put_stats(state, "build", s.build);
  put_stats(state, "query", s.query);
  put_stats(state, "single", s.single);
  put_stats(state, "warm", s.warm);
  put_stats(state, "dist_single", s.dist_single);
}

// One single-shot collide (build + first query), then `warm` repeats of the query on the same model.
bool measure_collide(benchmark::State& state, Method& m, const Arm& arm, int warm, Samples& s) {
  const auto t0 = Clock::now();
  m.set_configuration(arm);
  const double build = seconds_since(t0);
  const auto t1 = Clock::now();
  const bool hit = m.collide();
  const double query = seconds_since(t1);
  benchmark::DoNotOptimize(hit);
  state.SetIterationTime(build + query);
  s.build.push_back(build);
  s.query.push_back(query);
  s.single.push_back(build + query);
  std::vector<double> w;
  for (int r = 0; r < warm; ++r) {
    const auto t2 = Clock::now();
    const bool again = m.collide();
    benchmark::DoNotOptimize(again);
    w.push_back(seconds_since(t2));
  }
  if (!w.empty()) s.warm.push_back(percentile(w, 0.5));
  return hit;
}

// A fresh build and the first distance query after it.
std::optional<double> measure_distance(Method& m, const Arm& arm, Samples& s) {
  const auto t0 = Clock::now();
  m.set_configuration(arm);
  const std::optional<double> d = m.distance();
  const double t = seconds_since(t0);
  if (d) s.dist_single.push_back(t);
  return d;
}

std::size_t arm_triangles(const std::string& spec, const Arm& arm) {
  const auto colon = spec.find(':');
  if (colon == std::string::npos) return 0;
  const std::string family = spec.substr(0, colon);
  if (family == "fcl-mesh" || family == "bullet-gimpact" || family == "ode-opcode")
    return tessellate_arm(arm, CapModel::flat, std::stoi(spec.substr(colon + 1))).triangles.size();
  return 0;
}

void put_sizes(benchmark::State& state, const Method& m, const std::string& spec, const Arm& arm,
               const TriangleMesh& object) {
  state.counters["model_bytes"] = static_cast<double>(m.model_bytes());
  state.counters["object_bytes"] = static_cast<double>(m.object_bytes());
  state.counters["object_triangles"] = static_cast<double>(object.triangles.size());
  state.counters["arm_triangles"] = static_cast<double>(arm_triangles(spec, arm));
  const auto colon = spec.find(':');
  state.counters["resolution"] = colon == std::string::npos ? 0.0 : std::stod(spec.substr(colon + 1));
}

// One untimed build + collide + distance on a configuration outside every measured set, so that
// one-time costs (lazy initialisation, first-touch page faults) do not land on the first measured
// configuration. It does not warm any measured configuration.
void warm_up(Method& m, const ArmDescription& arm) {
  m.set_configuration(random_configurations(arm, 1, 0x5eed)[0]);
  benchmark::DoNotOptimize(m.collide());
  benchmark::DoNotOptimize(m.distance());
}

std::unique_ptr<Method> prepared_method(const std::string& spec, const Scene& sc, double* prepare_s = nullptr,
                                        CapModel caps = CapModel::flat) {
  std::unique_ptr<Method> m = make_method(spec, caps);
  const auto t0 = Clock::now();
  m->prepare(sc.object);
  if (prepare_s) *prepare_s = seconds_since(t0);
  warm_up(*m, sc.arm);
  return m;
}

// ---- Tables II and III --------------------------------------------------------------------------
void bench_paper(benchmark::State& state, const std::string& file, const std::string& scene_name, int k,
                 const std::string& spec) {
  const Scene& sc = scene(scene_name);
  const std::vector<Arm> arms = load_configs(file, sc);
  const Arm& arm = arms.at(static_cast<std::size_t>(k));
  std::unique_ptr<Method> m = prepared_method(spec, sc);
  Samples s;
  bool hit = false;
  for (auto _ : state) hit = measure_collide(state, *m, arm, g_profile.warm_repeats, s);
  put_samples(state, s);
  put_sizes(state, *m, spec, arm, sc.object);
  state.counters["collision"] = hit;
  state.counters["configs"] = 1;
}

// ---- Table IV -----------------------------------------------------------------------------------
void bench_random100(benchmark::State& state, const std::string& spec) {
  const Scene& sc = scene("teapot");
  std::vector<Arm> arms = load_configs("table4_random100_teapot.csv", sc);
  arms.resize(std::min(arms.size(), g_profile.random100));
  std::unique_ptr<Method> m = prepared_method(spec, sc);
  Samples s;
  std::size_t k = 0, hits = 0;
  for (auto _ : state) hits += measure_collide(state, *m, arms[k++ % arms.size()], g_profile.warm_repeats, s);
  put_samples(state, s);
  put_sizes(state, *m, spec, arms[0], sc.object);
  state.counters["collisions"] = static_cast<double>(hits);
  state.counters["configs"] = static_cast<double>(arms.size());
}

// ---- Resolution sweeps with accuracy --------------------------------------------------------------
struct Reference {
  std::vector<Arm> arms;
  std::vector<int> near;           // 1 for a near-contact configuration
  std::vector<bool> collide;       // reference verdict
  std::vector<double> distance;    // exact separation
  std::size_t unresolved = 0;      // oracle undecided: exact's verdict used
  std::size_t exact_disagrees = 0; // exact's verdict differs from the oracle's
};

const Reference& reference(const std::string& scene_name, CapModel caps) {
  static std::map<std::string, Reference> cache;
  const std::string key = scene_name + "/" + to_string(caps);
  auto it = cache.find(key);
  if (it != cache.end()) return it->second;
  const Scene& sc = scene(scene_name);
  Reference r;
  const Oracle oracle(sc.object, sc.closed);
  r.arms = random_configurations(sc.arm, g_profile.sweep_random, kSweepSeed);
  r.near.assign(r.arms.size(), 0);
  if (g_profile.sweep_near > 0) {
    const std::vector<Arm> near = near_contact_configurations(oracle, sc.arm, caps, g_profile.sweep_near,
                                                              g_profile.near_band, kSweepSeed, 1);
    r.arms.insert(r.arms.end(), near.begin(), near.end());
    r.near.resize(r.arms.size(), 1);
  }
  const ExactObject object = prepare_object(sc.object);
  OracleOptions options;
  options.decision_only = true;
  for (const Arm& a : r.arms) {
    const ArmMeshDistance d = distance(a, caps, object);
    const OracleResult o = oracle.evaluate(a, caps, options);
    bool verdict = d.collision;
    if (o.verdict == Verdict::unresolved) {
      ++r.unresolved;
    } else {
      verdict = o.verdict == Verdict::collide;
      r.exact_disagrees += verdict != d.collision;
    }
    r.collide.push_back(verdict);
    r.distance.push_back(d.distance);
  }
  return cache.emplace(key, std::move(r)).first->second;
}

void bench_sweep(benchmark::State& state, const std::string& scene_name, const std::string& spec, CapModel caps) {
  const Scene& sc = scene(scene_name);
  const Reference& ref = reference(scene_name, caps);
  double prepare_s = 0;
  std::unique_ptr<Method> m = prepared_method(spec, sc, &prepare_s, caps);
  Samples s;
  std::vector<double> abs_err, signed_err;
  std::size_t k = 0, fp = 0, fn = 0, hits = 0, ref_hits = 0, near_wrong = 0;
  bool has_distance = true;
  for (auto _ : state) {
    const std::size_t i = k++ % ref.arms.size();
    const bool hit = measure_collide(state, *m, ref.arms[i], g_profile.warm_repeats, s);
    // Methods without a distance (bullet-gimpact, ode-opcode, paper) say so on the first call.
    double d = 0;
    if (has_distance) {
      const std::optional<double> measured = measure_distance(*m, ref.arms[i], s);
      has_distance = measured.has_value();
      d = measured.value_or(0.0);
    }
    hits += hit;
    ref_hits += ref.collide[i];
    fp += hit && !ref.collide[i];
    fn += !hit && ref.collide[i];
    near_wrong += ref.near[i] && hit != ref.collide[i];
    if (has_distance && !ref.collide[i]) {
      signed_err.push_back(d - ref.distance[i]);
      abs_err.push_back(std::abs(d - ref.distance[i]));
    }
  }
  put_samples(state, s);
  put_sizes(state, *m, spec, ref.arms[0], sc.object);
  state.counters["round_caps"] = caps == CapModel::round;
  const double n = static_cast<double>(std::max<std::size_t>(k, 1));
  std::size_t near_count = 0;
  for (int x : ref.near) near_count += x;
  state.counters["configs"] = static_cast<double>(k);
  state.counters["near_configs"] = static_cast<double>(near_count);
  state.counters["collisions"] = static_cast<double>(hits);
  state.counters["ref_collisions"] = static_cast<double>(ref_hits);
  state.counters["false_positives"] = static_cast<double>(fp);
  state.counters["false_negatives"] = static_cast<double>(fn);
  state.counters["near_misclassified"] = static_cast<double>(near_wrong);
  state.counters["ref_free"] = n - static_cast<double>(ref_hits);
  // Rates: FP over reference-free configurations, FN over reference-colliding ones.
  state.counters["fp_rate"] = static_cast<double>(fp) / std::max(1.0, n - static_cast<double>(ref_hits));
  state.counters["fn_rate"] = static_cast<double>(fn) / std::max<double>(1.0, static_cast<double>(ref_hits));
  state.counters["ref_unresolved"] = static_cast<double>(ref.unresolved);
  state.counters["ref_exact_disagree"] = static_cast<double>(ref.exact_disagrees);
  state.counters["prepare_ms"] = 1e3 * prepare_s;
  if (!abs_err.empty()) {
    state.counters["dist_abs_err_median"] = percentile(abs_err, 0.5);
    state.counters["dist_abs_err_p95"] = percentile(abs_err, 0.95);
    state.counters["dist_abs_err_max"] = percentile(abs_err, 1.0);
    state.counters["dist_signed_err_mean"] = mean(signed_err);
  }
}

// ---- Object-resolution sweep (exact) ------------------------------------------------------------
struct ObjectCase {
  TriangleMesh mesh;
  std::string scene;  // whose arm ranges give the configurations
};

// The 69k bunny posed onto the 3,851-triangle one: turned like the bunny scene (both files are y-up:
// their extents have the same ratios), then scaled and moved onto its bounding box (largest extent
// and centre).
TriangleMesh bunny69k_like_scene() {
  const std::string path = datasets_dir() + "/cache/bunny-69k.obj";
  const Eigen::AlignedBox3d target = bounding_box(scene("bunny").object);
  MeshPose pose;
  pose.rpy = Vec3(1.5707963267948966, 0, 0);
  const Eigen::AlignedBox3d b = bounding_box(load_mesh(path, pose).mesh);
  pose.scale = target.sizes().maxCoeff() / b.sizes().maxCoeff();
  pose.translation = target.center() - pose.scale * b.center();
  return load_mesh(path, pose).mesh;
}

const ObjectCase& object_case(const std::string& name) {
  static std::map<std::string, ObjectCase> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  ObjectCase c;
  if (name == "bunny-3851") {
    c.mesh = scene("bunny").object;
    c.scene = "bunny";
  } else if (name == "bunny-69k") {
    c.mesh = bunny69k_like_scene();
    c.scene = "bunny";
  } else if (name.rfind("bunny-69k-dec", 0) == 0) {
    // CGAL edge-collapse decimations of the posed 69k bunny (same shape, fewer triangles).
    c.mesh = decimate(object_case("bunny-69k").mesh, std::stoi(name.substr(13)));
    c.scene = "bunny";
  } else if (name.rfind("sphere-", 0) == 0) {
    // The sphere scene's centre and radius (datasets/scenes/sphere.json) at each resolution.
    c.mesh = make_sphere_with_triangles(Vec3(0, 0, 0.41), 0.18, std::stoi(name.substr(7)));
    c.scene = "sphere";
  } else {
    throw std::logic_error("object_case: " + name);
  }
  return cache.emplace(name, std::move(c)).first->second;
}

void bench_object(benchmark::State& state, const std::string& name) {
  const ObjectCase& c = object_case(name);
  const Scene& sc = scene(c.scene);
  const std::vector<Arm> arms = random_configurations(sc.arm, g_profile.object_configs, kSweepSeed);
  std::unique_ptr<Method> m = make_method("exact", CapModel::flat);
  const auto t0 = Clock::now();
  m->prepare(c.mesh);
  const double prepare_s = seconds_since(t0);
  warm_up(*m, sc.arm);
  Samples s;
  std::size_t k = 0, hits = 0;
  for (auto _ : state) {
    const Arm& a = arms[k++ % arms.size()];
    hits += measure_collide(state, *m, a, g_profile.warm_repeats, s);
    measure_distance(*m, a, s);
  }
  put_samples(state, s);
  put_sizes(state, *m, "exact", arms[0], c.mesh);
  state.counters["prepare_ms"] = 1e3 * prepare_s;
  state.counters["collisions"] = static_cast<double>(hits);
  state.counters["configs"] = static_cast<double>(arms.size());
  state.counters["closed"] = analyze_topology(c.mesh).closed();
}

// ---- registration ---------------------------------------------------------------------------------
struct Point {
  std::string name;
  std::function<void(benchmark::State&)> run;
  std::int64_t iterations;
};

std::vector<Point> all_points(const Profile& p) {
  std::vector<Point> points;
  const auto reps = static_cast<std::int64_t>(p.paper_repetitions);
  for (const std::string& spec : p.paper_methods) {
    for (int k = 0; k < 3; ++k)
      points.push_back({"Paper/table2/teapot/" + spec + "/config" + std::to_string(k + 1),
                        [=](benchmark::State& s) { bench_paper(s, "paper_table2_teapot.csv", "teapot", k, spec); },
                        reps});
    for (int k = 0; k < 3; ++k)
      points.push_back({"Paper/table3/bunny/" + spec + "/config" + std::to_string(k + 4),
                        [=](benchmark::State& s) { bench_paper(s, "paper_table3_bunny.csv", "bunny", k, spec); },
                        reps});
    points.push_back({"Random100/teapot/" + spec, [=](benchmark::State& s) { bench_random100(s, spec); },
                      static_cast<std::int64_t>(p.random100)});
  }
  std::vector<std::string> sweep = {"exact", "paper"};
  for (const std::string family : {"fcl-mesh", "bullet-gimpact", "ode-opcode", "cgal-points"})
    for (int n : p.triangles) sweep.push_back(family + ":" + std::to_string(n));
  for (int k : p.capsules) sweep.push_back("fcl-capsules:" + std::to_string(k));
  const auto sweep_n = static_cast<std::int64_t>(p.sweep_random + p.sweep_near);
  for (const std::string& sc : p.sweep_scenes)
    for (const std::string& spec : sweep)
      points.push_back(
          {"Sweep/" + sc + "/" + spec, [=](benchmark::State& s) { bench_sweep(s, sc, spec, CapModel::flat); }, sweep_n});
  // Capsule chains model round ends: against the round-cap solid they converge (1/K^2), so the
  // equal-accuracy comparison with exact is made there too.
  std::vector<std::string> round = {"exact"};
  for (int k : p.capsules) round.push_back("fcl-capsules:" + std::to_string(k));
  for (const std::string& sc : p.sweep_scenes)
    for (const std::string& spec : round)
      points.push_back({"SweepRound/" + sc + "/" + spec,
                        [=](benchmark::State& s) { bench_sweep(s, sc, spec, CapModel::round); }, sweep_n});
  std::vector<std::string> objects = {"bunny-3851"};
  if (p.bunny69k) {
    objects.push_back("bunny-69k");
    for (int t : p.decimations) objects.push_back("bunny-69k-dec" + std::to_string(t));
  }
  for (int t : p.sphere_triangles) objects.push_back("sphere-" + std::to_string(t));
  for (const std::string& o : objects)
    points.push_back({"Object/" + o + "/exact", [=](benchmark::State& s) { bench_object(s, o); },
                      static_cast<std::int64_t>(p.object_configs)});
  return points;
}

}  // namespace

int main(int argc, char** argv) {
  std::string profile = "default";
  std::size_t shard = 0, shards = 1;
  bool list = false;
  std::vector<char*> rest = {argv[0]};
  try {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      auto value = [&](const std::string& flag) -> std::string {
        if (a.rfind(flag + "=", 0) == 0) return a.substr(flag.size() + 1);
        if (i + 1 >= argc) throw InputError(flag + ": missing value");
        return argv[++i];
      };
      if (a == "--profile" || a.rfind("--profile=", 0) == 0) {
        profile = value("--profile");
      } else if (a == "--shard" || a.rfind("--shard=", 0) == 0) {
        const std::string v = value("--shard");
        const auto slash = v.find('/');
        if (slash == std::string::npos) throw InputError("--shard: expected I/N, got '" + v + "'");
        shard = std::stoul(v.substr(0, slash));
        shards = std::stoul(v.substr(slash + 1));
        if (shards == 0 || shard >= shards) throw InputError("--shard: need 0 <= I < N, got '" + v + "'");
      } else if (a == "--list") {
        list = true;
      } else {
        rest.push_back(argv[i]);
      }
    }
    g_profile = profile_by_name(profile);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_methods: error: %s\n", e.what());
    return 2;
  }
  const std::vector<Point> points = all_points(g_profile);
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i % shards != shard) continue;
    if (list) {
      std::printf("%s\n", points[i].name.c_str());
      continue;
    }
    benchmark::RegisterBenchmark(points[i].name.c_str(), points[i].run)
        ->Iterations(std::max<std::int64_t>(1, points[i].iterations))
        ->UseManualTime()
        ->Unit(benchmark::kMicrosecond);
  }
  if (list) return 0;
  int bargc = static_cast<int>(rest.size());
  benchmark::Initialize(&bargc, rest.data());
  benchmark::AddCustomContext("profile", g_profile.name);
  benchmark::AddCustomContext("shard", std::to_string(shard) + "/" + std::to_string(shards));
  try {
    benchmark::RunSpecifiedBenchmarks();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_methods: error: %s\n", e.what());
    return 1;
  }
  benchmark::Shutdown();
  return 0;
}
