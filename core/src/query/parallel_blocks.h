#pragma once
// Parallel loop over std::thread (the core may not use TBB), shared by the batch queries against
// objects (batch.cpp) and the self-collision batches (self_collision.cpp). Each body(k) writes its
// own slot, so the output is that of the serial loop whatever the thread count or the schedule.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace cdecom::detail {

// Runs body(k) for k in [0, n). Threads claim chunks of kChunk indices from a shared counter, so a
// thread slowed by harder configurations or by another process on its core does not hold up the
// others (in one noisy run, contiguous halves kept 1.79 of two cores busy). Every chunk runs; the
// exception of the lowest failing chunk is rethrown, the one the serial loop would meet first.
template <class Body>
void parallel_blocks(std::size_t n, unsigned threads, Body body) {
  constexpr std::size_t kChunk = 32;  // about 0.1 ms of queries: the counter costs nothing beside it
  unsigned t = threads ? threads : std::max(1u, std::thread::hardware_concurrency());
  // No more threads than chunks: a thread that could claim none would only pay its start.
  t = static_cast<unsigned>(std::min<std::size_t>(t, std::max<std::size_t>((n + kChunk - 1) / kChunk, 1)));
  if (t <= 1) {
    for (std::size_t k = 0; k < n; ++k) body(k);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::mutex error_mutex;
  std::size_t error_chunk = n;
  std::exception_ptr error;
  auto run = [&]() {
    for (std::size_t lo; (lo = next.fetch_add(kChunk, std::memory_order_relaxed)) < n;) {
      try {
        for (std::size_t k = lo, hi = std::min(n, lo + kChunk); k < hi; ++k) body(k);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (lo < error_chunk) error_chunk = lo, error = std::current_exception();
      }
    }
  };
  // The calling thread works too, so a batch starts t - 1 threads, not t (a thread's start and
  // stack cost tens of microseconds, more than a small batch's queries).
  std::vector<std::thread> pool;
  pool.reserve(t - 1);
  for (unsigned i = 1; i < t; ++i) pool.emplace_back(run);
  run();
  for (auto& th : pool) th.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace cdecom::detail
