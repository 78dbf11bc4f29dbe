// Refinement of a local estimate on the map's distance field: a near estimate moves onto the
// true pose; in a corridor the position along it stays. Source:
// core/localizer/estimate_refinement.h.
#include "core/localizer/estimate_refinement.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>

#include "core/matching/global_scan_matcher.h"
#include "tests/support/pose_matchers.h"
#include "tests/support/test_rooms.h"

namespace dsloc {
namespace {

using ::testing::HasSubstr;
using testing_rooms::AsymmetricRoom;
using testing_rooms::Room;
using testing_rooms::ScanFrom;

std::string Message(const EstimateRefinementParams& p) {
  try {
    ValidateEstimateRefinementParams(p);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "accepted";
}

std::vector<Vec2> Points(const OccupancyGrid& world, const Pose2& truth) {
  return ScanPointsInBase(ScanFrom(world, truth), Pose2{}, 181);
}

TEST(EstimateRefinement, RejectsOutOfRangeAndNonFiniteValuesNamingTheKey) {
  EXPECT_EQ(Message({}), "accepted");
  EstimateRefinementParams p;
  p.window_xy = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT(Message(p), HasSubstr("window_xy"));
  p = {};
  p.window_theta = 0.6;
  EXPECT_THAT(Message(p), HasSubstr("window_theta"));
  p = {};
  p.window_xy = -0.1;
  EXPECT_THAT(Message(p), HasSubstr("window_xy"));
}

TEST(EstimateRefinement, DropsTheShiftAlongAnUnconstrainedDirectionOnly) {
  // Information 100 across (y) and 5 along (x), a corridor along x: the x part goes.
  EXPECT_THAT(ConstrainedShift(5.0, 0.0, 100.0, {0.1, 0.04}, 0.1), VecNear(Vec2{0.0, 0.04}, 1e-12));
  // The same turned by 45 deg: the part along (1, 1) / sqrt(2) goes.
  const Vec2 turned = ConstrainedShift(52.5, -47.5, 52.5, {0.1, 0.1}, 0.1);
  EXPECT_THAT(turned, VecNear(Vec2{0.0, 0.0}, 1e-12));
  // Both directions constrained (ratio 0.2 >= 0.1), or nothing measured: the shift stays.
  EXPECT_THAT(ConstrainedShift(20.0, 0.0, 100.0, {0.1, 0.04}, 0.1), VecNear(Vec2{0.1, 0.04}, 0.0));
  EXPECT_THAT(ConstrainedShift(0.0, 0.0, 0.0, {0.1, 0.04}, 0.1), VecNear(Vec2{0.1, 0.04}, 0.0));
}

TEST(EstimateRefinement, MovesANearEstimateOntoTheTruePose) {
  const OccupancyGrid room = AsymmetricRoom();
  const Pose2 truth{2.0, 1.5, 0.3};
  const EstimateRefiner refiner(room, {true, 0.15, 0.1});
  const Pose2 off{2.09, 1.43, 0.35};  // 0.11 m and 2.9 deg off
  // The field measures to occupied cell centres, the scan ends on cell faces: up to half a cell
  // (0.025 m) of bias remains.
  EXPECT_THAT(refiner.Refine(Points(room, truth), off), PoseNear(truth, 0.03, 0.005));
}

TEST(EstimateRefinement, KeepsThePositionAlongACorridorItCannotSeeTheEndsOf) {
  // 30 m x 2 m: from its middle the 8 m laser sees the side walls only.
  const OccupancyGrid corridor = Room(30.0, 2.0);
  const Pose2 truth{15.0, 1.0, 0.0};
  const EstimateRefiner refiner(corridor, {true, 0.15, 0.1});
  const Pose2 refined = refiner.Refine(Points(corridor, truth), {15.1, 1.06, 0.02});
  EXPECT_NEAR(refined.y, truth.y, 0.02);  // across: the walls pull it in
  EXPECT_NEAR(refined.theta, truth.theta, 0.01);
  EXPECT_NEAR(refined.x, 15.1, 0.01);  // along: unconstrained, left where it was
}

}  // namespace
}  // namespace dsloc
