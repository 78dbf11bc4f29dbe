// Ambiguity check: a margin at a unique true pose, none at a wrong pose or a twin; bad params.
// Source: core/localizer/ambiguity_check.h.
#include "core/localizer/ambiguity_check.h"

#include <gtest/gtest.h>

#include <numbers>

#include "core/common/random.h"
#include "tests/support/synthetic_hall.h"
#include "tests/support/synthetic_scan.h"

namespace dsloc {
namespace {

std::vector<Vec2> PointsSeenFrom(const OccupancyGrid& world, const Pose2& pose) {
  Rng rng = Rng::Stream(5, "test/scan");
  return ScanPointsInBase(SimulateScan(world, pose, 0.01, rng), Pose2{}, 90);
}

TEST(CheckAmbiguity, TheTruePoseInAnIrregularHallBeatsEveryOtherPlace) {
  const OccupancyGrid hall = SyntheticHall(0.05);
  const AmbiguityParams p;
  const GlobalScanMatcher matcher(hall, p.match);
  const Pose2 truth{5.2, 12.3, 0.4};
  const AmbiguityVerdict v = CheckAmbiguity(matcher, PointsSeenFrom(hall, truth), truth, p);
  EXPECT_TRUE(v.agrees);
  EXPECT_GT(v.Margin(p.rival_floor), 0.0);
}

TEST(CheckAmbiguity, AWrongEstimateHasTheTruthAsABetterRival) {
  const OccupancyGrid hall = SyntheticHall(0.05);
  const AmbiguityParams p;
  const GlobalScanMatcher matcher(hall, p.match);
  const Pose2 truth{3.0, 20.0, -1.0};
  const Pose2 twin{2.95, 3.85, -1.01};  // in the alike bay 16 m down the hall
  const AmbiguityVerdict v = CheckAmbiguity(matcher, PointsSeenFrom(hall, truth), twin, p);
  ASSERT_TRUE(v.rival.has_value());
  EXPECT_LT(Distance(v.rival->pose, truth), 0.2);
  EXPECT_GT(v.RivalRatio(), 1.0);
  EXPECT_LE(v.Margin(p.rival_floor), 0.0);
}

TEST(CheckAmbiguity, ASymmetricRoomLeavesNoMarginForItsTwin) {
  const OccupancyGrid room = EmptyRoom(6.0, 4.0, 0.05);
  const AmbiguityParams p;
  const GlobalScanMatcher matcher(room, p.match);
  const Pose2 truth{2.0, 1.5, 0.3};
  const AmbiguityVerdict v = CheckAmbiguity(matcher, PointsSeenFrom(room, truth), truth, p);
  ASSERT_TRUE(v.rival.has_value());  // the pose turned by 180 degrees about the room's centre
  EXPECT_LT(Distance(v.rival->pose, Pose2{4.0, 2.5, 0.0}), 0.2);
  EXPECT_LT(v.Margin(p.rival_floor), 0.05);
}

TEST(CheckAmbiguity, AnOwnMatchAwayFromTheEstimateDoesNotAgree) {
  const OccupancyGrid hall = SyntheticHall(0.05);
  const AmbiguityParams p;
  const GlobalScanMatcher matcher(hall, p.match);
  const Pose2 truth{5.2, 12.3, 0.4};
  const Pose2 off{5.8, 12.3, 0.4};  // 0.6 m: inside the own window, beyond agree_xy
  const AmbiguityVerdict v = CheckAmbiguity(matcher, PointsSeenFrom(hall, truth), off, p);
  EXPECT_FALSE(v.agrees);
  EXPECT_EQ(v.Margin(p.rival_floor), 0.0);
}

TEST(ValidateAmbiguityParams, RejectsOutOfRangeValues) {
  AmbiguityParams p;
  p.rival_floor = 1.5;
  EXPECT_THROW(ValidateAmbiguityParams(p), std::invalid_argument);
  p = {};
  p.confirmations = 0;
  EXPECT_THROW(ValidateAmbiguityParams(p), std::invalid_argument);
  p = {};
  p.evidence = std::numeric_limits<double>::infinity();
  EXPECT_THROW(ValidateAmbiguityParams(p), std::invalid_argument);
}

}  // namespace
}  // namespace dsloc
