// A*'s open list pops in the order of an exact priority queue on (f, g, cell), ties included.
// Source: core/planning/open_list.h.
#include "core/planning/open_list.h"

#include <gtest/gtest.h>

#include <functional>
#include <queue>
#include <tuple>
#include <vector>

#include "core/common/random.h"

namespace dsloc {
namespace {

TEST(OpenList, PopsInTheOrderOfAnExactPriorityQueue) {
  Rng rng(5);
  OpenList open;
  using Key = std::tuple<double, double, int>;
  std::priority_queue<Key, std::vector<Key>, std::greater<Key>> reference;
  int popped = 0;
  for (int round = 0; round < 20000; ++round) {
    // Few distinct f and g values, so ties on f and on (f, g) are common.
    if (reference.empty() || rng.Uniform() < 0.6) {
      const OpenEntry e{static_cast<double>(rng.UniformIndex(30)),
                        static_cast<double>(rng.UniformIndex(5)),
                        static_cast<int>(rng.UniformIndex(100000))};
      open.push(e);
      reference.emplace(e.f, e.g, e.cell);
    } else {
      ASSERT_FALSE(open.empty());
      const auto [f, g, cell] = reference.top();
      EXPECT_EQ(open.top().f, f);
      EXPECT_EQ(open.top().g, g);
      ASSERT_EQ(open.top().cell, cell) << "pop " << popped;
      open.pop();
      reference.pop();
      ++popped;
    }
  }
  EXPECT_GT(popped, 5000);
  EXPECT_EQ(open.empty(), reference.empty());
}

}  // namespace
}  // namespace dsloc
