// Line features: segment round trip, sensor-frame transform with range cull, a room's four walls.
// Source: core/features/feature_map.h.
#include "core/features/feature_map.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numbers>

#include "tests/support/pose_matchers.h"
#include "tests/support/synthetic_hall.h"

namespace dsloc {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(FeatureMap, SegmentRoundTripsThroughRhoThetaExtent) {
  const LineFeature f = FeatureFromSegment({1.0, -2.0}, {1.0, 3.0});  // the line x = 1
  EXPECT_NEAR(f.rho, 1.0, 1e-12);
  EXPECT_NEAR(AngleDistance(f.theta, 0.0), 0.0, 1e-12);
  EXPECT_NEAR(f.Length(), 5.0, 1e-12);
  EXPECT_THAT(f.Start(), VecNear(Vec2{1.0, -2.0}, 1e-12));
  EXPECT_THAT(f.End(), VecNear(Vec2{1.0, 3.0}, 1e-12));
}

TEST(FeatureMap, ToSensorFrameTransformsAndCullsByRange) {
  const LineFeature wall = FeatureFromSegment({4.0, -5.0}, {4.0, 5.0});  // x = 4
  const auto seen = ToSensorFrame(wall, Pose2{1.0, 0.0, kPi / 2}, 25.0);
  ASSERT_TRUE(seen.has_value());
  EXPECT_NEAR(seen->rho, 3.0, 1e-12);
  EXPECT_NEAR(AngleDistance(seen->theta, -kPi / 2), 0.0, 1e-12);  // wall on the sensor's right
  const auto behind = ToSensorFrame(wall, Pose2{6.0, 0.0, 0.0}, 25.0);  // sensor past the wall
  ASSERT_TRUE(behind.has_value());
  EXPECT_NEAR(behind->rho, 2.0, 1e-12);
  EXPECT_NEAR(AngleDistance(behind->theta, kPi), 0.0, 1e-12);
  EXPECT_FALSE(ToSensorFrame(wall, Pose2{40.0, 0.0, 0.0}, 25.0).has_value());
}

TEST(FeatureMap, ExtractsTheFourWallsOfARoom) {
  const FeatureMap m = ExtractFeatureMap(EmptyRoom(6.0, 4.0, 0.05));
  // Inner faces at x = 0, x = 6, y = 0, y = 4; wall cell centres lie 0.025-0.075 m outside.
  struct Wall {
    double rho, theta;
  };
  for (const Wall w :
       {Wall{0.05, kPi}, Wall{6.05, 0.0}, Wall{0.05, -kPi / 2}, Wall{4.05, kPi / 2}}) {
    bool found = false;
    for (const LineFeature& f : m.lines) {
      found = found || (AngleDistance(f.theta, w.theta) < 2.0 * kPi / 180 &&
                        std::abs(f.rho - w.rho) < 0.1 && f.Length() > 3.5);
    }
    EXPECT_TRUE(found) << "wall rho " << w.rho << " theta " << w.theta;
  }
  EXPECT_LE(m.lines.size(), 8u);
  for (const LineFeature& f : m.lines) EXPECT_GE(f.Length(), 2.0 - 0.05);
}

}  // namespace
}  // namespace dsloc
