// Parallel loop over std::thread (parallel_blocks.h).
#include "cdecom/query/batch.h"

#include <algorithm>
#include <exception>
#include <string>
#include <thread>

#include "cdecom/error.h"
#include "parallel_blocks.h"

namespace cdecom {
using detail::parallel_blocks;

std::vector<std::uint8_t> collide_batch(const std::vector<Arm>& arms, CapModel caps, const ExactObject& object,
                                        const QueryOptions& options, unsigned threads) {
  validate_arms(arms, caps);
  std::vector<std::uint8_t> out(arms.size(), 0);
  parallel_blocks(arms.size(), threads, [&](std::size_t k) { out[k] = collide(arms[k], caps, object, options); });
  return out;
}

std::vector<ArmMeshDistance> distance_batch(const std::vector<Arm>& arms, CapModel caps,
                                            const ExactObject& object, const QueryOptions& options,
                                            unsigned threads) {
  validate_arms(arms, caps);
  std::vector<ArmMeshDistance> out(arms.size());
  parallel_blocks(arms.size(), threads, [&](std::size_t k) { out[k] = distance(arms[k], caps, object, options); });
  return out;
}

}  // namespace cdecom
