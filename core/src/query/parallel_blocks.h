#pragma once
// Deterministic static partition over std::thread (the core may not use TBB), shared by the batch
// queries against objects (batch.cpp) and the self-collision batches (self_collision.cpp).
#include <algorithm>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace cdecom::detail {

// Runs body(k) for k in [0, n) on contiguous blocks; rethrows the first block's exception.
template <class Body>
void parallel_blocks(std::size_t n, unsigned threads, Body body) {
  unsigned t = threads ? threads : std::max(1u, std::thread::hardware_concurrency());
  t = static_cast<unsigned>(std::min<std::size_t>(t, std::max<std::size_t>(n, 1)));
  if (t <= 1) {
    for (std::size_t k = 0; k < n; ++k) body(k);
    return;
  }
  const std::size_t block = (n + t - 1) / t;
  std::vector<std::exception_ptr> errors(t);
  auto run = [&](unsigned i) {
    try {
      const std::size_t lo = i * block, hi = std::min(n, lo + block);
      for (std::size_t k = lo; k < hi; ++k) body(k);
    } catch (...) {
      errors[i] = std::current_exception();
    }
  };
  // The calling thread takes block 0, so a batch starts t - 1 threads, not t (a thread's start
  // and stack cost tens of microseconds, more than a small batch's queries).
  std::vector<std::thread> pool;
  pool.reserve(t - 1);
  for (unsigned i = 1; i < t; ++i) pool.emplace_back(run, i);
  run(0);
  for (auto& th : pool) th.join();
  for (auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace cdecom::detail
