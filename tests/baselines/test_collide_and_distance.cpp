// Method::collide_and_distance (what `cdecom check` calls) must answer exactly as collide() then
// distance(): for exact and exact-nobvh (one distance query) and for a method on the default path,
// on seeded near-contact cases (about half colliding) and on the clear ones.
#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <string>

#include "baseline_scenes.h"

using namespace cdecom;
using namespace cdecom::test;

TEST(CollideAndDistance, SameAnswersAsTheTwoQueries) {
  std::vector<Case> cases = near_contact_cases(60, 0.01, 4242);
  cases.push_back({octarm(), far_object()});
  cases.push_back({octarm(), crossing_box(octarm())});
  for (const char* spec : {"exact", "exact-nobvh", "paper"}) {
    for (const CapModel caps : {CapModel::flat, CapModel::round}) {
      if (std::string(spec) == "paper" && caps == CapModel::round) continue;  // flat caps only
      std::unique_ptr<Method> m = make_method(spec, caps);
      int hits = 0;
      // Brute force costs a few milliseconds per query: a third of the cases is enough there.
      const std::size_t n = std::string(spec) == "exact-nobvh" ? cases.size() / 3 : cases.size();
      for (std::size_t k = 0; k < n; ++k) {
        m->prepare(cases[k].object);
        m->set_configuration(cases[k].arm);
        const bool hit = m->collide();
        const std::optional<double> d = m->distance();
        const Method::Answer a = m->collide_and_distance();
        EXPECT_EQ(a.collision, hit) << spec << " case " << k;
        ASSERT_EQ(a.distance.has_value(), d.has_value()) << spec << " case " << k;
        if (d) {
          EXPECT_EQ(*a.distance, *d) << spec << " case " << k;
        }
        hits += hit;
      }
      EXPECT_GT(hits, static_cast<int>(n) / 5) << spec;
      EXPECT_LT(hits, static_cast<int>(n) - static_cast<int>(n) / 5) << spec;
    }
  }
}
