// Google Benchmark timings and accuracy of every method on the same configurations
// (architecture.md "Benchmark protocol"). One benchmark per point:
//   Paper/<table>/<scene>/<method>/config<k>   Tables II and III: the paper's Fig. 8 configurations
//   Random100/teapot/<method>                  Table IV: 100 random configurations
//   Headline/teapot                            every method and variant on Table IV's set, in ONE
//                                              process, interleaved (order shuffled per configuration)
//   Tessellate/<N>                             the arm mesh made new vs moved in place
//   Sweep/<scene>/<method>                     resolution sweeps: time and accuracy per N, K or voxel R
//   SweepRound/<scene>/<method>                the same for exact, capsules and octrees against round caps
//   Object/<object>/exact                      object-resolution sweep of the exact method
// Every iteration is single-shot: set_configuration (kinematics, or tessellation + hierarchy build
// or refit) and the FIRST query after it; the reported (manual) time is that single-shot time.
// Tables II/III are cold: before each repetition the method is moved to another configuration and
// the CPU caches are flushed, so nothing of the measured configuration is warm. Counters give
// medians and quartiles of build, first query, single-shot, warm (the same query repeated on the
// unchanged model, measured apart) and, where a method has one, single-shot distance.
// Accuracy counters compare each verdict with the reference, the certified CGAL oracle
// (groundtruth/): configurations it leaves unresolved are counted (ref_unresolved) and excluded,
// never decided by a method under test; distance errors are the distance from each method's
// distance to the oracle's certified bracket (0 inside it).
//
// Extra flags (before Google Benchmark's own): --profile smoke|default|full, --shard I/N
// (register only points with index % N == I), --list (print the points and exit).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <functional>
#include <memory>
#include <optional>
#include <random>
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
constexpr std::uint64_t kHeadlineSeed = 20121;  // the headline's method order per configuration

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

// Overwrites a buffer larger than this machine's last-level cache, so the next query finds none of
// its data cached (the protocol's "untouched cache path").
void flush_caches() {
  static std::vector<unsigned char> buffer(64u << 20);
  static unsigned char round = 0;
  ++round;
  for (std::size_t i = 0; i < buffer.size(); i += 64) buffer[i] = static_cast<unsigned char>(round + i);
  benchmark::DoNotOptimize(buffer.data());
  benchmark::ClobberMemory();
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

// Triangles of the arm mesh of a tessellated method (its layout is fixed per arm), else 0.
std::size_t arm_triangles(const std::string& spec, const Arm& arm, const ArmDescription& description) {
  const auto colon = spec.find(':');
  if (colon == std::string::npos) return 0;
  const std::string family = spec.substr(0, colon);
  if (family == "fcl-mesh" || family == "bullet-gimpact" || family == "ode-opcode")
    return tessellate_arm(arm, tessellation_layout(description, CapModel::flat, std::stoi(spec.substr(colon + 1))))
        .triangles.size();
  return 0;
}

void put_sizes(benchmark::State& state, const Method& m, const std::string& spec, const Arm& arm,
               const ArmDescription& description, const TriangleMesh& object) {
  state.counters["model_bytes"] = static_cast<double>(m.model_bytes());
  state.counters["object_bytes"] = static_cast<double>(m.object_bytes());
  state.counters["object_triangles"] = static_cast<double>(object.triangles.size());
  state.counters["arm_triangles"] = static_cast<double>(arm_triangles(spec, arm, description));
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
  m->prepare_arm(sc.arm);
  const auto t0 = Clock::now();
  m->prepare(sc.object);
  if (prepare_s) *prepare_s = seconds_since(t0);
  warm_up(*m, sc.arm);
  return m;
}

// ---- Tables II and III --------------------------------------------------------------------------
// Cold single-shot: each repetition first moves the method to another configuration (untimed) and
// flushes the caches, then times set_configuration + the first query. Warm is measured apart.
void bench_paper(benchmark::State& state, const std::string& file, const std::string& scene_name, int k,
                 const std::string& spec) {
  const Scene& sc = scene(scene_name);
  const std::vector<Arm> arms = load_configs(file, sc);
  const Arm& arm = arms.at(static_cast<std::size_t>(k));
  const std::vector<Arm> others = random_configurations(sc.arm, 16, 0xc01d);
  std::unique_ptr<Method> m = prepared_method(spec, sc);
  Samples s;
  bool hit = false;
  std::size_t r = 0;
  for (auto _ : state) {
    m->set_configuration(others[r++ % others.size()]);  // untimed (manual time)
    benchmark::DoNotOptimize(m->collide());
    flush_caches();
    hit = measure_collide(state, *m, arm, 0, s);
  }
  for (int w = 0; w < g_profile.warm_repeats; ++w) {
    const auto t0 = Clock::now();
    benchmark::DoNotOptimize(m->collide());
    s.warm.push_back(seconds_since(t0));
  }
  state.counters["cold"] = 1;
  put_samples(state, s);
  put_sizes(state, *m, spec, arm, sc.arm, sc.object);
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
  put_sizes(state, *m, spec, arms[0], sc.arm, sc.object);
  state.counters["collisions"] = static_cast<double>(hits);
  state.counters["configs"] = static_cast<double>(arms.size());
}

// ---- Headline: every method and variant interleaved in one process -------------------------------
// For each configuration of Table IV's set the methods run in an order shuffled with a stored seed,
// so drift of the machine hits all alike. Per method: single-shot collide (set_configuration +
// first query) median and quartiles, its parts, and how many verdicts differ from the same
// family's rebuild variant (refit must change the time, never the answer).
std::string rebuild_variant(const std::string& spec) {
  const auto first = spec.find(':');
  if (first == std::string::npos) return spec;
  const auto second = spec.find(':', first + 1);
  return second == std::string::npos ? spec : spec.substr(0, second);
}

void bench_headline(benchmark::State& state, const std::vector<std::string>& specs) {
  const Scene& sc = scene("teapot");
  std::vector<Arm> arms = load_configs("table4_random100_teapot.csv", sc);
  arms.resize(std::min(arms.size(), g_profile.random100));
  std::vector<std::unique_ptr<Method>> methods;
  for (const std::string& spec : specs) methods.push_back(prepared_method(spec, sc));
  std::vector<Samples> samples(specs.size());
  std::vector<std::vector<int>> verdicts(specs.size());
  std::vector<std::size_t> order(specs.size());
  for (std::size_t j = 0; j < order.size(); ++j) order[j] = j;
  std::mt19937_64 shuffle(kHeadlineSeed);
  std::size_t k = 0;
  for (auto _ : state) {
    const Arm& arm = arms[k++ % arms.size()];
    std::shuffle(order.begin(), order.end(), shuffle);
    double total = 0;
    for (std::size_t j : order) {
      verdicts[j].push_back(measure_collide(state, *methods[j], arm, 0, samples[j]));
      total += samples[j].single.back();
    }
    state.SetIterationTime(total);
  }
  for (std::size_t j = 0; j < specs.size(); ++j) {
    const std::string key = "m=" + methods[j]->name() + "|";
    const Samples& x = samples[j];
    state.counters[key + "single_us_median"] = 1e6 * percentile(x.single, 0.5);
    state.counters[key + "single_us_p25"] = 1e6 * percentile(x.single, 0.25);
    state.counters[key + "single_us_p75"] = 1e6 * percentile(x.single, 0.75);
    state.counters[key + "single_us_mean"] = 1e6 * mean(x.single);
    state.counters[key + "build_us_median"] = 1e6 * percentile(x.build, 0.5);
    state.counters[key + "query_us_median"] = 1e6 * percentile(x.query, 0.5);
    std::size_t hits = 0, differ = 0;
    const auto base = std::find(specs.begin(), specs.end(), rebuild_variant(specs[j]));
    for (std::size_t c = 0; c < verdicts[j].size(); ++c) {
      hits += verdicts[j][c];
      if (base != specs.end()) differ += verdicts[j][c] != verdicts[static_cast<std::size_t>(base - specs.begin())][c];
    }
    state.counters[key + "collisions"] = static_cast<double>(hits);
    state.counters[key + "verdicts_differ_from_rebuild"] = static_cast<double>(differ);
    state.counters[key + "model_bytes"] = static_cast<double>(methods[j]->model_bytes());
  }
  state.counters["configs"] = static_cast<double>(arms.size());
  state.counters["methods"] = static_cast<double>(specs.size());
  state.counters["order_seed"] = static_cast<double>(kHeadlineSeed);
}

std::vector<std::string> headline_methods(const Profile& p) {
  std::vector<std::string> specs = {"exact", "paper"};
  for (int n : p.headline_triangles) {
    const std::string N = std::to_string(n);
    for (const char* v : {"", ":refit"}) {
      specs.push_back("ode-opcode:" + N + v);
      specs.push_back("bullet-gimpact:" + N + v);
    }
    for (const char* v : {"", ":refit", ":aabb", ":aabb:refit", ":rss", ":rss:refit", ":kios", ":kios:refit"})
      specs.push_back("fcl-mesh:" + N + v);
    specs.push_back("cgal-points:" + N);
  }
  specs.push_back("fcl-capsules:16");
  return specs;
}

// ---- The tessellation's own cost: a new mesh vs the same mesh moved in place --------------------
void bench_tessellate(benchmark::State& state, int n) {
  const Scene& sc = scene("teapot");
  std::vector<Arm> arms = load_configs("table4_random100_teapot.csv", sc);
  arms.resize(std::min(arms.size(), g_profile.random100));
  const TessellationLayout layout = tessellation_layout(sc.arm, CapModel::flat, n);
  TriangleMesh moved = tessellate_arm(arms[0], layout);
  std::vector<double> fresh, move;
  std::size_t k = 0;
  for (auto _ : state) {
    const Arm& arm = arms[k++ % arms.size()];
    auto t0 = Clock::now();
    const TriangleMesh mesh = tessellate_arm(arm, layout);
    benchmark::DoNotOptimize(mesh.vertices.data());
    fresh.push_back(seconds_since(t0));
    t0 = Clock::now();
    update_tessellation(arm, layout, moved.vertices);
    benchmark::DoNotOptimize(moved.vertices.data());
    move.push_back(seconds_since(t0));
    state.SetIterationTime(fresh.back());
  }
  put_stats(state, "new", fresh);
  put_stats(state, "move", move);
  state.counters["resolution"] = n;
  state.counters["arm_triangles"] = static_cast<double>(moved.triangles.size());
  state.counters["arm_vertices"] = static_cast<double>(moved.vertices.size());
  state.counters["configs"] = static_cast<double>(arms.size());
}

// ---- Resolution sweeps with accuracy --------------------------------------------------------------
struct Reference {
  std::vector<Arm> arms;
  std::vector<int> near;         // 1 for a near-contact configuration
  std::vector<Verdict> verdict;  // the oracle's: collide, free, or unresolved (excluded)
  std::vector<double> lo, hi;    // its certified bracket of the separation
  std::size_t unresolved = 0;
};

// The certified oracle on every sweep configuration, with a separation bracket (not decision
// mode: distance errors are measured against it). Never a method under test.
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
  for (const Arm& a : r.arms) {
    const OracleResult o = oracle.evaluate(a, caps);
    r.unresolved += o.verdict == Verdict::unresolved;
    r.verdict.push_back(o.verdict);
    r.lo.push_back(o.lo);
    r.hi.push_back(o.hi);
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
  std::size_t judged = 0, near_count = 0;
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
    if (ref.verdict[i] == Verdict::unresolved) continue;  // counted in ref_unresolved, judged nowhere
    const bool truth = ref.verdict[i] == Verdict::collide;
    ++judged;
    near_count += ref.near[i];
    ref_hits += truth;
    fp += hit && !truth;
    fn += !hit && truth;
    near_wrong += ref.near[i] && hit != truth;
    if (has_distance && !truth) {
      // Outside the certified bracket [lo, hi] by this much (0 inside it), with the sign of the side.
      const double e = d > ref.hi[i] ? d - ref.hi[i] : (d < ref.lo[i] ? d - ref.lo[i] : 0.0);
      signed_err.push_back(e);
      abs_err.push_back(std::abs(e));
    }
  }
  put_samples(state, s);
  put_sizes(state, *m, spec, ref.arms[0], sc.arm, sc.object);
  state.counters["round_caps"] = caps == CapModel::round;
  const double n = static_cast<double>(judged);
  state.counters["configs"] = static_cast<double>(judged);
  state.counters["configs_run"] = static_cast<double>(k);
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
  put_sizes(state, *m, "exact", arms[0], sc.arm, c.mesh);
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
  points.push_back({"Headline/teapot", [=](benchmark::State& s) { bench_headline(s, headline_methods(p)); },
                    static_cast<std::int64_t>(p.random100)});
  for (int n : p.triangles)
    points.push_back({"Tessellate/" + std::to_string(n), [=](benchmark::State& s) { bench_tessellate(s, n); },
                      static_cast<std::int64_t>(p.random100)});
  // Every tessellated family in both modes: refit must match rebuild's accuracy exactly.
  std::vector<std::string> sweep = {"exact", "paper"};
  for (const std::string family : {"fcl-mesh", "bullet-gimpact", "ode-opcode"})
    for (int n : p.triangles)
      for (const char* v : {"", ":refit"}) sweep.push_back(family + ":" + std::to_string(n) + v);
  for (int n : p.triangles) sweep.push_back("cgal-points:" + std::to_string(n));
  for (int k : p.capsules) sweep.push_back("fcl-capsules:" + std::to_string(k));
  // The planners' representation (an occupancy octree against capsules), by voxel edge.
  for (int r : p.voxels_mm) sweep.push_back("fcl-octree:" + std::to_string(r) + ":16");
  const auto sweep_n = static_cast<std::int64_t>(p.sweep_random + p.sweep_near);
  for (const std::string& sc : p.sweep_scenes)
    for (const std::string& spec : sweep)
      points.push_back(
          {"Sweep/" + sc + "/" + spec, [=](benchmark::State& s) { bench_sweep(s, sc, spec, CapModel::flat); }, sweep_n});
  // Capsule chains model round ends: against the round-cap solid they converge (1/K^2), so the
  // equal-accuracy comparison with exact is made there too.
  std::vector<std::string> round = {"exact"};
  for (int k : p.capsules) round.push_back("fcl-capsules:" + std::to_string(k));
  for (int r : p.voxels_mm) round.push_back("fcl-octree:" + std::to_string(r) + ":16");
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
