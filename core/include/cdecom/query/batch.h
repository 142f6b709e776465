#pragma once
// Many arm configurations against one object, over all cores with std::thread. Threads take
// chunks of configurations as they finish, each result written to its own slot, so the output is
// bit-identical to the serial loop whatever the thread count.
#include <cstdint>
#include <vector>

#include "cdecom/query/arm_mesh.h"

namespace cdecom {

// threads = 0 uses std::thread::hardware_concurrency(). Every configuration is validated before
// any work starts; the first bad one raises InputError prefixed with "configuration k:" (1-based).
std::vector<std::uint8_t> collide_batch(const std::vector<Arm>& arms, CapModel caps, const ExactObject& object,
                                        const QueryOptions& options = {}, unsigned threads = 0);

std::vector<ArmMeshDistance> distance_batch(const std::vector<Arm>& arms, CapModel caps,
                                            const ExactObject& object, const QueryOptions& options = {},
                                            unsigned threads = 0);

}  // namespace cdecom
