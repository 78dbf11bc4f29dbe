// Walker contacts: overlapping walkers separated sharing their closing speed, pushed off obstacles.
// Source: sim/walker_contacts.h.
#include "sim/walker_contacts.h"

#include <gtest/gtest.h>

namespace dsloc {
namespace {

TEST(SeparateWalkers, OverlappingWalkersEndTouchingWithTheirClosingSpeedShared) {
  WalkerDisc a{{0.0, 0.0}, {1.0, 0.0}, 0.3};
  WalkerDisc b{{0.5, 0.0}, {-1.0, 0.5}, 0.3};
  ASSERT_TRUE(SeparateWalkers(a, b));
  EXPECT_NEAR((b.position - a.position).Norm(), 0.6, 1e-12);
  EXPECT_NEAR(a.position.x, -0.05, 1e-12);  // each moved half the 0.1 m overlap
  EXPECT_NEAR(b.position.x, 0.55, 1e-12);
  // Along the line of centres both now move at the mean (0); across it nothing changed.
  EXPECT_NEAR(a.velocity.x, 0.0, 1e-12);
  EXPECT_NEAR(b.velocity.x, 0.0, 1e-12);
  EXPECT_NEAR(b.velocity.y, 0.5, 1e-12);
  EXPECT_FALSE(SeparateWalkers(a, b));  // touching is not overlapping
}

TEST(SeparateWalkers, SeparatingWalkersKeepTheirSpeed) {
  WalkerDisc a{{0.0, 0.0}, {-1.0, 0.0}, 0.3};
  WalkerDisc b{{0.5, 0.0}, {1.0, 0.0}, 0.3};
  ASSERT_TRUE(SeparateWalkers(a, b));
  EXPECT_EQ(a.velocity.x, -1.0);
  EXPECT_EQ(b.velocity.x, 1.0);
}

TEST(PushOutOfObstacle, FromOutsideAndFromInsideTheOutline) {
  // Centre 0.2 m from a wall point straight below, radius 0.3: up by 0.1 m, downward speed gone.
  WalkerDisc w{{0.0, 0.2}, {0.5, -1.0}, 0.3};
  ASSERT_TRUE(PushOutOfObstacle(w, {{0.0, 0.0}, 0.2}, {}));
  EXPECT_NEAR(w.position.y, 0.3, 1e-12);
  EXPECT_NEAR(w.velocity.y, 0.0, 1e-12);
  EXPECT_NEAR(w.velocity.x, 0.5, 1e-12);
  // Centre inside, 0.1 m below the outline point above it: leaves through it, ends touching.
  WalkerDisc in{{0.0, -0.1}, {0.0, 0.0}, 0.3};
  ASSERT_TRUE(PushOutOfObstacle(in, {{0.0, 0.0}, 0.0}, {}));
  EXPECT_NEAR(in.position.y, 0.3, 1e-12);
  // Clear of it: untouched.
  WalkerDisc clear{{0.0, 1.0}, {0.0, -1.0}, 0.3};
  EXPECT_FALSE(PushOutOfObstacle(clear, {{0.0, 0.0}, 1.0}, {}));
  EXPECT_EQ(clear.velocity.y, -1.0);
}

TEST(PushOutOfObstacle, AMovingObstacleCarriesTheWalkerAlong) {
  // The robot below comes up at 0.8 m/s; a walker standing on its outline is taken along.
  WalkerDisc w{{0.0, 0.25}, {0.0, 0.0}, 0.3};
  ASSERT_TRUE(PushOutOfObstacle(w, {{0.0, 0.0}, 0.25}, {0.0, 0.8}));
  EXPECT_NEAR(w.velocity.y, 0.8, 1e-12);
}

}  // namespace
}  // namespace dsloc
