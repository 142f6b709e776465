// Configuration sets: see configuration_sets.h for the near-contact construction.
#include "cdecom/groundtruth/configuration_sets.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

#include "cdecom/error.h"
#include "cdecom/io/random_configurations.h"

namespace cdecom {

namespace {

std::size_t parse_count(const std::string& text, const std::string& whole) {
  char* end = nullptr;
  errno = 0;
  const long long n = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno == ERANGE || n < 1 || n > 100'000'000)
    throw InputError("--set '" + whole + "': the count must be a positive integer");
  return static_cast<std::size_t>(n);
}

std::uint64_t mix(std::uint64_t seed, std::uint64_t k) {  // splitmix64 of (seed, k)
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (k + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

Arm scaled(const Arm& a, double t) {
  Arm b = a;
  for (Section& s : b.sections) s.s *= t;
  return b;
}

// One candidate: the configuration in the target window, or nothing.
std::optional<Arm> near_candidate(const Oracle& oracle, const Arm& base, CapModel caps, bool free_side,
                                  double band) {
  OracleOptions decide;
  decide.decision_only = true;
  constexpr double t_short = 0.05;
  const OracleResult r1 = oracle.evaluate(base, caps, decide);
  if (r1.verdict != Verdict::collide || r1.contained) return std::nullopt;
  const OracleResult r0 = oracle.evaluate(scaled(base, t_short), caps, decide);
  if (r0.verdict != Verdict::free) return std::nullopt;

  // Refined evaluations: the bracket narrow against the window, the collision side refined too.
  OracleOptions fine;
  fine.stop_at_collision = false;
  fine.tolerance_rel = 0.05;  // loose far from contact; band/8 decides near it
  fine.tolerance_abs = 0;  // set per call below (relative to L inside the oracle)
  const double target = free_side ? band / 2 : -band / 2;
  auto in_window = [&](const OracleResult& r) {
    return free_side ? r.verdict == Verdict::free && r.clearance_lo >= band / 1000 && r.clearance_hi <= band
                     : r.verdict == Verdict::collide && !r.contained && r.clearance_lo >= -band &&
                           r.clearance_hi <= -band / 1000;
  };
  auto eval = [&](double t, double& f) {
    Arm a = scaled(base, t);
    double L = oracle.object_scale() + a.base.translation().cwiseAbs().maxCoeff(), wmax = 0;
    for (const Section& s : a.sections) L += s.s, wmax = std::max(wmax, s.w);
    OracleOptions o = fine;
    o.tolerance_abs = band / 8 / (L + wmax);
    const OracleResult r = oracle.evaluate(a, caps, o);
    f = (r.clearance_lo + r.clearance_hi) / 2 - target;
    return r;
  };
  // Illinois on f(t) = c(t) − target, between tp (f > 0) and tn (f < 0).
  double tp = t_short, tn = 1.0, fp = 0, fn = 0;
  (void)eval(tp, fp);
  const OracleResult rn = eval(tn, fn);
  if (in_window(rn)) return scaled(base, tn);
  if (!(fp > 0) || !(fn < 0) || !std::isfinite(fp) || !std::isfinite(fn)) return std::nullopt;
  int side = 0;
  for (int it = 0; it < 80; ++it) {
    double t = (tp * fn - tn * fp) / (fn - fp);
    const double lo = std::min(tp, tn), hi = std::max(tp, tn), span = hi - lo;
    if (!(t > lo + 1e-3 * span && t < hi - 1e-3 * span)) t = (tp + tn) / 2;
    if (span < 1e-15) break;
    double f = 0;
    const OracleResult r = eval(t, f);
    if (in_window(r)) return scaled(base, t);
    if (r.verdict == Verdict::unresolved || r.contained || !std::isfinite(f)) return std::nullopt;
    if (f > 0) {
      tp = t, fp = f;
      if (side == 1) fn /= 2;
      side = 1;
    } else {
      tn = t, fn = f;
      if (side == -1) fp /= 2;
      side = -1;
    }
  }
  return std::nullopt;
}

}  // namespace

ConfigurationSetSpec parse_configuration_set(const std::string& text) {
  ConfigurationSetSpec s;
  const auto c1 = text.find(':');
  const std::string kind = text.substr(0, c1);
  if (c1 == std::string::npos) throw InputError("--set '" + text + "': expected random:N or near:N:BAND");
  if (kind == "random") {
    s.kind = ConfigurationSetSpec::Kind::random;
    s.count = parse_count(text.substr(c1 + 1), text);
    s.name = "random" + std::to_string(s.count);
    return s;
  }
  if (kind != "near") throw InputError("--set '" + text + "': expected random:N or near:N:BAND");
  const auto c2 = text.find(':', c1 + 1);
  if (c2 == std::string::npos) throw InputError("--set '" + text + "': near needs a band (near:N:BAND)");
  s.kind = ConfigurationSetSpec::Kind::near;
  s.count = parse_count(text.substr(c1 + 1, c2 - c1 - 1), text);
  const std::string band = text.substr(c2 + 1);
  char* end = nullptr;
  s.band = std::strtod(band.c_str(), &end);
  if (band.empty() || *end != '\0' || !(s.band > 0 && s.band < 1))
    throw InputError("--set '" + text + "': the band must be a number in (0, 1), relative to the tube radius");
  s.name = "near" + std::to_string(s.count) + "-" + band;
  return s;
}

void parallel_for(std::size_t n, int threads, const std::function<void(std::size_t)>& f) {
  threads = std::max(1, std::min<int>(threads, static_cast<int>(std::max<std::size_t>(n, 1))));
  if (threads == 1) {
    for (std::size_t k = 0; k < n; ++k) f(k);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::exception_ptr error;
  std::mutex m;
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t)
    pool.emplace_back([&] {
      for (std::size_t k; (k = next++) < n;) {
        try {
          f(k);
        } catch (...) {
          std::lock_guard<std::mutex> lock(m);
          if (!error) error = std::current_exception();
          next = n;
        }
      }
    });
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
}

std::vector<Arm> near_contact_configurations(const Oracle& oracle, const ArmDescription& desc, CapModel caps,
                                             std::size_t count, double band_rel, std::uint64_t seed, int threads,
                                             NearContactStats* stats) {
  double wmin = 1e300;
  for (const SectionShape& s : desc.sections) wmin = std::min(wmin, s.radius);
  const double band = band_rel * wmin;
  const std::size_t want_free = (count + 1) / 2, want_coll = count / 2;
  std::vector<Arm> free_set, coll_set;
  NearContactStats st;
  const std::size_t batch = 64;
  for (std::size_t first = 0; free_set.size() < want_free || coll_set.size() < want_coll; first += batch) {
    if (first > 200 * std::max<std::size_t>(count, 10))
      throw std::runtime_error("near-contact set: too few candidates reach the window (scene misses the arm?)");
    std::vector<std::optional<Arm>> out(batch);
    parallel_for(batch, threads, [&](std::size_t k) {
      const std::size_t id = first + k;
      const bool free_side = id % 2 == 0;
      if (free_side ? free_set.size() >= want_free : coll_set.size() >= want_coll) return;
      const Arm base = random_configurations(desc, 1, mix(seed, id))[0];
      out[k] = near_candidate(oracle, base, caps, free_side, band);
    });
    for (std::size_t k = 0; k < batch; ++k) {
      const std::size_t id = first + k;
      const bool free_side = id % 2 == 0;
      std::vector<Arm>& dst = free_side ? free_set : coll_set;
      if (dst.size() >= (free_side ? want_free : want_coll)) continue;
      ++st.candidates;
      if (out[k])
        dst.push_back(*out[k]);
      else
        ++st.rejected;
    }
  }
  if (stats) *stats = st;
  free_set.insert(free_set.end(), coll_set.begin(), coll_set.end());
  return free_set;
}

std::vector<Arm> make_configuration_set(const ConfigurationSetSpec& spec, const Oracle& oracle,
                                        const ArmDescription& arm, CapModel caps, std::uint64_t seed, int threads,
                                        NearContactStats* stats) {
  if (spec.kind == ConfigurationSetSpec::Kind::random) return random_configurations(arm, spec.count, seed);
  return near_contact_configurations(oracle, arm, caps, spec.count, spec.band, seed, threads, stats);
}

}  // namespace cdecom
