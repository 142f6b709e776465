// Callgrind driver for the exact core (scripts/make_core_performance.py): runs a fixed number of
// bench_exact's queries inside one function, cdecom_measured_queries, so that
//   valgrind --tool=callgrind --toggle-collect=cdecom_measured_queries build/bin/core_counts ...
// counts the instructions of those queries alone (fixture loading excluded) and, run with
// --instr-atstart=no (instrumentation is switched on around the queries only, or call counts would
// include the fixture's), the calls into the (sub-arc, triangle) kernel, i.e. the pairs reaching it.
// Instruction counts repeat exactly, unlike times on a shared machine. Prints the queries' checksum,
// then "instrumented" when built with valgrind's header (else the kernel calls include the setup).
//   core_counts SCENE QUERY CAPS TRAVERSAL N
//     SCENE teapot|bunny|sphere|bunny-69k|sphere-N|sections-S (benchmarks/exact_fixture.h);
//     QUERY prepare|collide|collide_query|distance|clearance|motion|motion_hint|kernel (motion: distance
//     along 20-step interpolations between consecutive configurations; motion_hint: seeded, distance_hint.h);
//     CAPS flat|round; TRAVERSAL bvh|nobvh; N queries (configurations 0..N-1 of bench_exact's 2,000)
#include <cstdio>
#include <cstdlib>
#include <string>

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>  // Debian's valgrind package (scripts/setup)
#define CDECOM_HAVE_CALLGRIND 1
#else
#define CDECOM_HAVE_CALLGRIND 0
#endif

#include "cdecom/distance/subarc_triangle.h"
#include "cdecom/error.h"
#include "cdecom/query/clearance_above.h"
#include "cdecom/query/distance_hint.h"
#include "exact_fixture.h"

using namespace cdecom;

namespace core_counts {

enum class Query { prepare, collide, collide_query, distance, clearance, motion, motion_hint, kernel };

struct Job {
  const bench::ExactFixture* f = nullptr;
  Query query = Query::collide;
  CapModel caps = CapModel::flat;
  QueryOptions options;
  int n = 0;
};

}  // namespace core_counts
using core_counts::Job;
using core_counts::Query;

// Not inlined and not static: callgrind's --toggle-collect finds it by this name.
extern "C" __attribute__((noinline)) double cdecom_measured_queries(const Job* job) {
  double sum = 0;
  if (job->query == Query::kernel) {
    const bench::KernelPairs& p = bench::kernel_pairs();
    for (int k = 0; k < job->n; ++k) {
      const auto& t = p.triangles[static_cast<std::size_t>(k) % p.triangles.size()];
      sum += distance_subarc_triangle(p.arcs[static_cast<std::size_t>(k) % p.arcs.size()], t[0], t[1], t[2]).distance;
    }
    return sum;
  }
  const bench::ExactFixture& f = *job->f;
  const int c = job->caps == CapModel::flat ? 0 : 1;
  PreparedArm scratch;
  int hint = -1;
  for (int k = 0; k < job->n; ++k) {
    const std::size_t i = static_cast<std::size_t>(k) % f.arms.size();
    switch (job->query) {
      case Query::prepare:  // prepare_arm alone: validation, kinematics, bounds
        prepare_arm(f.arms[i], job->caps, scratch);
        sum += scratch.scale;
        break;
      case Query::collide:  // single-shot: the one-call collide (prepare + query), as bench_exact's single_shot
        sum += collide(f.arms[i], job->caps, f.object, job->options);
        break;
      case Query::collide_query:
        sum += collide(f.prepared[c][i], f.object, job->options);
        break;
      case Query::distance:
        prepare_arm(f.arms[i], job->caps, scratch);
        sum += distance(scratch, f.object, job->options).distance;
        break;
      case Query::clearance:  // clearance_above(t = 1 cm): the motion check's early-exit question
        prepare_arm(f.arms[i], job->caps, scratch);
        sum += clearance_above(scratch, f.object, 0.01, job->options);
        break;
      case Query::motion:       // distance along a motion: 20 steps from configuration j to j + 1
      case Query::motion_hint:  // the same, each query seeded with the previous witness triangle
      {
        const std::size_t j = (static_cast<std::size_t>(k) / 20) % (f.arms.size() - 1);
        const double u = (k % 20) / 20.0;
        Arm a = f.arms[j];
        for (std::size_t q = 0; q < a.sections.size(); ++q) {
          const Section& b = f.arms[j + 1].sections[q];
          a.sections[q].kappa += u * (b.kappa - a.sections[q].kappa);
          a.sections[q].s += u * (b.s - a.sections[q].s);
          a.sections[q].phi += u * (b.phi - a.sections[q].phi);
        }
        prepare_arm(a, job->caps, scratch);
        const ArmMeshDistance d = job->query == Query::motion ? distance(scratch, f.object, job->options)
                                                              : distance_from_hint(scratch, f.object, hint, job->options);
        hint = d.triangle;
        sum += d.distance;
        break;
      }
      case Query::kernel:
        break;
    }
  }
  return sum;
}

int main(int argc, char** argv) {
  if (argc != 6) {
    std::fprintf(stderr, "usage: core_counts SCENE prepare|collide|collide_query|distance|clearance|motion|motion_hint|kernel flat|round bvh|nobvh N\n");
    return 2;
  }
  Job job;
  const std::string q = argv[2], caps = argv[3], tr = argv[4];
  if (q == "prepare") job.query = Query::prepare;
  else if (q == "collide") job.query = Query::collide;
  else if (q == "collide_query") job.query = Query::collide_query;
  else if (q == "distance") job.query = Query::distance;
  else if (q == "clearance") job.query = Query::clearance;
  else if (q == "motion") job.query = Query::motion;
  else if (q == "motion_hint") job.query = Query::motion_hint;
  else if (q == "kernel") job.query = Query::kernel;
  else {
    std::fprintf(stderr, "core_counts: unknown query '%s'\n", argv[2]);
    return 2;
  }
  if (caps != "flat" && caps != "round") {
    std::fprintf(stderr, "core_counts: caps must be flat or round, not '%s'\n", argv[3]);
    return 2;
  }
  if (tr != "bvh" && tr != "nobvh") {
    std::fprintf(stderr, "core_counts: traversal must be bvh or nobvh, not '%s'\n", argv[4]);
    return 2;
  }
  job.caps = caps == "flat" ? CapModel::flat : CapModel::round;
  job.options.traversal = tr == "bvh" ? Traversal::bvh : Traversal::brute_force;
  job.n = std::atoi(argv[5]);
  if (job.n <= 0) {
    std::fprintf(stderr, "core_counts: N must be a positive integer, not '%s'\n", argv[5]);
    return 2;
  }
  try {
    if (job.query != Query::kernel) job.f = &bench::exact_fixture(argv[1]);
    else bench::kernel_pairs();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "core_counts: %s\n", e.what());
    return 2;
  }
#if CDECOM_HAVE_CALLGRIND
  CALLGRIND_START_INSTRUMENTATION;
#endif
  const double checksum = cdecom_measured_queries(&job);
#if CDECOM_HAVE_CALLGRIND
  CALLGRIND_STOP_INSTRUMENTATION;
#endif
  std::printf("%.17g\n%s\n", checksum, CDECOM_HAVE_CALLGRIND ? "instrumented" : "not instrumented");
  return 0;
}
