// The global scan matcher: the pose over the whole map, min score, exclusion, window, bad params.
// Source: core/matching/global_scan_matcher.h.
#include "core/matching/global_scan_matcher.h"

#include <gtest/gtest.h>

#include <numbers>

#include "core/common/random.h"
#include "tests/support/pose_matchers.h"
#include "tests/support/synthetic_hall.h"
#include "tests/support/synthetic_scan.h"

namespace dsloc {
namespace {

std::vector<Vec2> PointsSeenFrom(const OccupancyGrid& world, const Pose2& pose) {
  Rng rng = Rng::Stream(3, "test/scan");
  return ScanPointsInBase(SimulateScan(world, pose, 0.01, rng), Pose2{}, 90);
}

TEST(GlobalScanMatcher, FindsThePoseOverTheWholeMap) {
  const OccupancyGrid hall = SyntheticHall(0.05);
  const GlobalScanMatcher matcher(hall, {});
  for (const Pose2 truth : {Pose2{5.2, 12.3, 0.4}, Pose2{3.1, 28.7, -2.0}, Pose2{8.4, 5.6, 2.9}}) {
    const auto best = matcher.Best(PointsSeenFrom(hall, truth), 0.0, {});
    ASSERT_TRUE(best.has_value());
    EXPECT_THAT(best->pose, PoseNear(truth, 0.1, 0.05));
    EXPECT_GT(best->score, 0.8);
  }
}

TEST(GlobalScanMatcher, MinScoreAboveTheBestFindsNothing) {
  const OccupancyGrid hall = SyntheticHall(0.05);
  const GlobalScanMatcher matcher(hall, {});
  const auto points = PointsSeenFrom(hall, {5.2, 12.3, 0.4});
  const auto best = matcher.Best(points, 0.0, {});
  ASSERT_TRUE(best.has_value());
  EXPECT_FALSE(matcher.Best(points, best->score, {}).has_value());
}

TEST(GlobalScanMatcher, ExclusionGivesTheBestRivalElsewhere) {
  const OccupancyGrid hall = SyntheticHall(0.05);
  const GlobalScanMatcher matcher(hall, {});
  const Pose2 truth{5.2, 12.3, 0.4};
  const auto points = PointsSeenFrom(hall, truth);
  const auto best = matcher.Best(points, 0.0, {});
  const auto rival = matcher.Best(points, 0.0, {}, MatchExclusion{truth, 1.0, 0.5});
  ASSERT_TRUE(best.has_value() && rival.has_value());
  EXPECT_TRUE(Distance(rival->pose, truth) >= 1.0 ||
              AngleDistance(rival->pose.theta, truth.theta) >= 0.5);
  EXPECT_LT(rival->score, best->score);
}

TEST(GlobalScanMatcher, WindowSearchStaysInsideItsWindow) {
  const OccupancyGrid hall = SyntheticHall(0.05);
  const GlobalScanMatcher matcher(hall, {});
  const Pose2 truth{5.2, 12.3, 0.4};
  const auto points = PointsSeenFrom(hall, truth);
  const Pose2 guess{5.4, 12.1, 0.45};
  const auto near = matcher.Best(points, 0.0, {guess, 0.3, 0.1});
  ASSERT_TRUE(near.has_value());
  EXPECT_THAT(near->pose, PoseNear(truth, 0.1, 0.05));
  // A window far from the truth still answers, inside the window, with a worse score.
  const Pose2 far{5.0, 25.0, 0.4};
  const auto elsewhere = matcher.Best(points, 0.0, {far, 0.3, 0.1});
  ASSERT_TRUE(elsewhere.has_value());
  EXPECT_LE(Distance(elsewhere->pose, far), 0.3 * std::numbers::sqrt2 + 0.1);
  EXPECT_LT(elsewhere->score, near->score);
}

TEST(GlobalScanMatcher, RejectsBadParameters) {
  const OccupancyGrid room = EmptyRoom(4.0, 3.0, 0.1);
  GlobalMatchParams p;
  p.angular_step = 0.0;
  EXPECT_THROW(GlobalScanMatcher(room, p), std::invalid_argument);
  p = {};
  p.grid.sigma = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(GlobalScanMatcher(room, p), std::invalid_argument);
  p = {};
  p.depth = 40;
  EXPECT_THROW(GlobalScanMatcher(room, p), std::invalid_argument);
}

TEST(ScanPointsInBase, KeepsAtMostMaxPointsOfTheValidReturns) {
  LaserScan s = PaperScanGeometry();
  for (std::size_t i = 0; i < s.ranges.size(); ++i) s.ranges[i] = i % 2 ? kNoReturn : 2.0;
  EXPECT_EQ(ScanPointsInBase(s, {}, 1000).size(), 91u);
  EXPECT_EQ(ScanPointsInBase(s, {}, 30).size(), 30u);
  const auto p = ScanPointsInBase(s, Pose2{1.0, 0.0, 0.0}, 1000);
  EXPECT_NEAR(p.front().x, 1.0, 1e-12);  // beam 0 points along -y of the laser
  EXPECT_NEAR(p.front().y, -2.0, 1e-12);
}

}  // namespace
}  // namespace dsloc
