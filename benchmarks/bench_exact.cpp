// Google Benchmark timings of the exact core (issue 17 targets: boolean single-shot ≤ 2 µs teapot / 2.5 µs
// bunny, distance ≤ 10 µs teapot flat, kernel ≤ 0.5 µs, batch ≥ 10⁶ configurations/s on 2 cores). Each benchmark walks a
// fixed, seeded set of random configurations in a scene placed so that about half collide, so
// every iteration is a different configuration (single-shot, as a planner sees it). The counter
// median_us is the median over configurations; the reported time is their mean.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "cdecom/distance/subarc_subarc.h"
#include "cdecom/distance/subarc_triangle.h"
#include "cdecom/io/random_configurations.h"
#include "cdecom/io/scene.h"
#include "cdecom/query/arm_mesh.h"
#include "cdecom/query/batch.h"
#include "cdecom/query/clearance_above.h"
#include "cdecom/query/self_collision.h"
#include "exact_fixture.h"

using namespace cdecom;

namespace {

using Fixture = bench::ExactFixture;
const Fixture& fixture(const std::string& name) { return bench::exact_fixture(name); }

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

enum class Query { collide, distance, clearance };

// single_shot: the one-call form per configuration, as a planner calls it (validation, kinematics,
// the bounds it needs and the query); otherwise the arm is prepared beforehand (prepare_arm, every
// bound) and only the query is timed.
void run(benchmark::State& state, const std::string& scene, Query query, CapModel caps, Traversal traversal,
         bool single_shot) {
  const Fixture& f = fixture(scene);
  const int c = caps == CapModel::flat ? 0 : 1;
  QueryOptions options;
  options.traversal = traversal;
  std::vector<double> us;
  us.reserve(1 << 16);
  PreparedArm scratch;
  std::size_t k = 0, collisions = 0;
  for (auto _ : state) {
    const std::size_t i = k++ % f.arms.size();
    const auto t0 = std::chrono::steady_clock::now();
    const PreparedArm* arm = &f.prepared[c][i];
    if (single_shot && query != Query::collide) {  // distance and clearance prepare every bound either way
      prepare_arm(f.arms[i], caps, scratch);
      arm = &scratch;
    }
    bool hit;
    if (query == Query::collide) {
      hit = single_shot ? collide(f.arms[i], caps, f.object, options) : collide(*arm, f.object, options);
    } else if (query == Query::clearance) {
      hit = !clearance_above(*arm, f.object, 0.01, options);  // "hit": clearance ≤ 1 cm
    } else {
      const ArmMeshDistance d = distance(*arm, f.object, options);
      benchmark::DoNotOptimize(d.distance);
      hit = d.collision;
    }
    benchmark::DoNotOptimize(hit);
    collisions += hit;
    if (us.size() < us.capacity())
      us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  state.counters["median_us"] = median(us);
  state.counters["collide_frac"] = static_cast<double>(collisions) / std::max<std::size_t>(k, 1);
  state.counters["triangles"] = static_cast<double>(f.object.mesh.triangles.size());
  state.counters["object_bytes"] = static_cast<double>(f.object.bytes());
  state.counters["arm_bytes"] = static_cast<double>(f.prepared[c][0].bytes());
}

void register_all() {
  for (const std::string scene : {"teapot", "bunny", "sphere", "bunny-69k"}) {
    for (const CapModel caps : {CapModel::flat, CapModel::round}) {
      const std::string cm = caps == CapModel::flat ? "flat" : "round";
      for (const Traversal tr : {Traversal::bvh, Traversal::brute_force}) {
        // Brute force over 69,666 triangles takes a tenth of a second per query: BVH only there.
        if (scene == "bunny-69k" && tr == Traversal::brute_force) continue;
        const std::string t = tr == Traversal::bvh ? "bvh" : "nobvh";
        benchmark::RegisterBenchmark(("Exact/collide/" + scene + "/" + cm + "/" + t + "/single_shot").c_str(),
                                     [=](benchmark::State& s) { run(s, scene, Query::collide, caps, tr, true); });
        benchmark::RegisterBenchmark(("Exact/collide/" + scene + "/" + cm + "/" + t + "/query_only").c_str(),
                                     [=](benchmark::State& s) { run(s, scene, Query::collide, caps, tr, false); });
        benchmark::RegisterBenchmark(("Exact/distance/" + scene + "/" + cm + "/" + t + "/single_shot").c_str(),
                                     [=](benchmark::State& s) { run(s, scene, Query::distance, caps, tr, true); });
        // clearance_above(t = 1 cm), the early-exit lower-bound query of motion checks.
        benchmark::RegisterBenchmark(("Exact/clearance/" + scene + "/" + cm + "/" + t + "/single_shot").c_str(),
                                     [=](benchmark::State& s) { run(s, scene, Query::clearance, caps, tr, true); });
      }
    }
  }
}

// Batch throughput: all 2,000 configurations against the teapot over all cores.
void BM_Batch(benchmark::State& state, const std::string& scene, unsigned threads) {
  const Fixture& f = fixture(scene);
  for (auto _ : state) {
    auto hits = collide_batch(f.arms, CapModel::flat, f.object, {}, threads);
    benchmark::DoNotOptimize(hits.data());
  }
  state.counters["configs_per_s"] =
      benchmark::Counter(static_cast<double>(f.arms.size()) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK_CAPTURE(BM_Batch, teapot_all_cores, std::string("teapot"), 0u)->UseRealTime();
BENCHMARK_CAPTURE(BM_Batch, teapot_one_core, std::string("teapot"), 1u)->UseRealTime();
BENCHMARK_CAPTURE(BM_Batch, bunny_all_cores, std::string("bunny"), 0u)->UseRealTime();

// The Python module's reference (python/README.md): one collide_batch call over 100,000 seeded
// configurations of the teapot scene (seed 2012, as Arm.random(100000, 2012) gives them).
void BM_Batch100k(benchmark::State& state) {
  const Fixture& f = fixture("teapot");
  static const std::vector<Arm> arms = random_configurations(f.scene.arm, 100000, 2012);
  for (auto _ : state) {
    auto hits = collide_batch(arms, CapModel::flat, f.object, {}, 0);
    benchmark::DoNotOptimize(hits.data());
  }
  state.counters["configs_per_s"] =
      benchmark::Counter(static_cast<double>(arms.size()) * state.iterations(), benchmark::Counter::kIsRate);
}
// Process CPU time (all threads) beside the wall time: on a shared machine the work done is steadier.
BENCHMARK(BM_Batch100k)->Name("Batch100k/teapot/all_cores")->UseRealTime()->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);

// The kernel alone: random (sub-arc, triangle) pairs near the arc, like the pairs the BVH lets through.
void BM_Kernel(benchmark::State& state) {
  const bench::KernelPairs& p = bench::kernel_pairs();
  const auto& arcs = p.arcs;
  const auto& tris = p.triangles;
  std::size_t k = 0;
  std::vector<double> us;
  us.reserve(1 << 20);
  for (auto _ : state) {
    const std::size_t i = k++ & 4095;
    const auto t0 = std::chrono::steady_clock::now();
    const SubArcTriangleResult r = distance_subarc_triangle(arcs[i], tris[i][0], tris[i][1], tris[i][2]);
    benchmark::DoNotOptimize(r.distance);
    if (us.size() < us.capacity())
      us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  state.counters["median_us"] = median(us);  // includes two clock reads (about 0.04 µs)
}
BENCHMARK(BM_Kernel);

// The arc–arc kernel alone (motion-and-planning.md §4): random sub-arc pairs within ~0.1 m of each
// other, like the section pairs the sphere culling lets through.
void BM_ArcArcKernel(benchmark::State& state) {
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<SubArc> a, b;
  for (int i = 0; i < 4096; ++i) {
    Arm arm;
    arm.sections = {{8 * u(rng), 0.3, 3 * u(rng), 0.04}};
    a.push_back(make_subarcs(arm, forward_kinematics(arm))[0]);
    Arm other;
    other.base.translation() = a.back().point(0.5) + 0.1 * Vec3(u(rng), u(rng), u(rng));
    other.base.linear() = Eigen::AngleAxisd(3 * u(rng), Vec3(u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
    other.sections = {{10 * u(rng), 0.25, 3 * u(rng), 0.03}};
    b.push_back(make_subarcs(other, forward_kinematics(other))[0]);
  }
  std::size_t k = 0;
  std::vector<double> us;
  us.reserve(1 << 20);
  for (auto _ : state) {
    const std::size_t i = k++ & 4095;
    const auto t0 = std::chrono::steady_clock::now();
    const SubArcSubArcResult r = distance_subarc_subarc(a[i], b[i]);
    benchmark::DoNotOptimize(r.distance);
    if (us.size() < us.capacity())
      us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  state.counters["median_us"] = median(us);  // includes two clock reads (about 0.04 µs)
}
BENCHMARK(BM_ArcArcKernel);

// Whole-arm self queries, single-shot (prepare_arm + query) on the teapot scene's 3-section arm,
// random configurations (the same 2000 as the object benchmarks).
void BM_Self(benchmark::State& state, CapModel caps, bool distance_query) {
  const Fixture& f = fixture("teapot");
  std::size_t k = 0;
  std::vector<double> us;
  us.reserve(1 << 20);
  PreparedArm prepared;
  int hits = 0;
  for (auto _ : state) {
    const Arm& a = f.arms[k++ % f.arms.size()];
    const auto t0 = std::chrono::steady_clock::now();
    prepare_arm(a, caps, prepared);
    if (distance_query) {
      const SelfDistance d = self_distance(prepared);
      hits += d.collision;
      benchmark::DoNotOptimize(d.distance);
    } else {
      hits += self_collide(prepared);
    }
    if (us.size() < us.capacity())
      us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  state.counters["median_us"] = median(us);
  state.counters["self_colliding_fraction"] = static_cast<double>(hits) / std::max<std::size_t>(k, 1);
}
BENCHMARK_CAPTURE(BM_Self, collide_flat, CapModel::flat, false);
BENCHMARK_CAPTURE(BM_Self, collide_round, CapModel::round, false);
BENCHMARK_CAPTURE(BM_Self, distance_flat, CapModel::flat, true);
BENCHMARK_CAPTURE(BM_Self, distance_round, CapModel::round, true);

}  // namespace

int main(int argc, char** argv) {
  register_all();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
