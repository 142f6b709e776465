// Batch queries over std::thread: bit-identical to the serial loop for any thread count.
#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <random>
#include <stdexcept>
#include <string>

#include "cdecom/error.h"
#include "cdecom/mesh/procedural.h"
#include "cdecom/query/batch.h"
#include "parallel_blocks.h"
#include "query_test_util.h"

using namespace cdecom;
using namespace cdecom::testing;

namespace {
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(const Vec3& a, const Vec3& b) { return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0; }
}  // namespace

TEST(Batch, BitIdenticalToSerialForAnyThreadCount) {
  std::mt19937_64 rng(61);
  const ExactObject o = prepare_object(make_sphere_with_triangles(Vec3(0.3, 0.2, 0.6), 0.35, 320));
  std::vector<Arm> arms;
  for (int k = 0; k < cases(10000); ++k) arms.push_back(random_arm(rng));
  for (CapModel caps : {CapModel::flat, CapModel::round}) {
    std::vector<std::uint8_t> hit;
    std::vector<ArmMeshDistance> dist;
    for (const Arm& a : arms) {
      hit.push_back(collide(a, caps, o));
      dist.push_back(distance(a, caps, o));
    }
    int hits = 0;
    for (auto h : hit) hits += h;
    EXPECT_GT(hits, 0);
    EXPECT_LT(hits, static_cast<int>(arms.size()));
    for (unsigned threads : {1u, 2u, 3u, 8u, 0u}) {
      EXPECT_EQ(collide_batch(arms, caps, o, {}, threads), hit) << threads;
      const auto d = distance_batch(arms, caps, o, {}, threads);
      ASSERT_EQ(d.size(), dist.size());
      for (std::size_t k = 0; k < d.size(); ++k) {
        ASSERT_TRUE(same_bits(d[k].distance, dist[k].distance)) << k;
        ASSERT_EQ(d[k].collision, dist[k].collision);
        ASSERT_EQ(d[k].section, dist[k].section);
        ASSERT_EQ(d[k].triangle, dist[k].triangle);
        ASSERT_TRUE(same_bits(d[k].on_arm, dist[k].on_arm) && same_bits(d[k].on_object, dist[k].on_object));
      }
    }
  }
}

TEST(Batch, BadConfigurationIsNamedAndNothingRuns) {
  const ExactObject o = prepare_object(make_box(Vec3(-1, -1, -1), Vec3(1, 1, 1)));
  std::vector<Arm> arms(5, default_arm());
  arms[3].sections[0].w = 1.5;  // |κ|w ≥ 1: flat caps reject it
  try {
    collide_batch(arms, CapModel::flat, o, {}, 2);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("configuration 4: section 1"), std::string::npos) << e.what();
  }
  EXPECT_EQ(collide_batch(arms, CapModel::round, o, {}, 2).size(), 5u);
  EXPECT_TRUE(collide_batch({}, CapModel::round, o).empty());
}

// The loop under every batch: each index runs exactly once, whatever the size against the chunk and
// the thread count, and the exception rethrown is the lowest index's, as in the serial loop.
TEST(ParallelBlocks, EveryIndexOnceAndTheFirstErrorWins) {
  for (std::size_t n : {0u, 1u, 31u, 32u, 33u, 1000u, 4097u}) {
    for (unsigned threads : {1u, 2u, 3u, 8u, 0u}) {
      std::vector<std::atomic<int>> runs(n);
      detail::parallel_blocks(n, threads, [&](std::size_t k) { runs[k].fetch_add(1); });
      for (std::size_t k = 0; k < n; ++k)
        ASSERT_EQ(runs[k].load(), 1) << "n " << n << " threads " << threads << " k " << k;
    }
  }
  for (unsigned threads : {1u, 2u, 3u, 8u}) {
    std::atomic<int> ran{0};
    try {
      detail::parallel_blocks(1000, threads, [&](std::size_t k) {
        ran.fetch_add(1);
        if (k == 999 || k == 700 || k == 100) throw std::runtime_error(std::to_string(k));
      });
      FAIL() << "expected an exception, threads " << threads;
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "100") << threads;
    }
    EXPECT_GT(ran.load(), 100) << threads;
  }
}
