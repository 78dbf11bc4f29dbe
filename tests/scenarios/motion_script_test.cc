// A motion script plays its segments in order, then stops or, when looping, starts again.
// Source: scenarios/motion_script.h.
#include "scenarios/motion_script.h"

#include <gtest/gtest.h>

namespace dsloc {
namespace {

TEST(MotionScript, SegmentsInOrderThenStop) {
  MotionScript m;
  m.segments = {{2.0, {0.5, 0, 0}}, {1.0, {0, 0, 0.3}}};
  EXPECT_EQ(m.At(0.0).vx, 0.5);
  EXPECT_EQ(m.At(1.99).vx, 0.5);
  EXPECT_EQ(m.At(2.5).w, 0.3);
  EXPECT_EQ(m.At(3.5), Twist{});
  m.loop = true;
  EXPECT_EQ(m.At(3.5).vx, 0.5);
}

}  // namespace
}  // namespace dsloc
