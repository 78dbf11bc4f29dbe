// Odometry from scans: metre steps and half-radian turns recovered against the map from the last
// estimate and against the previous scan (with or without a map); no returns, no motion.
// Source: core/matching/scan_odometry.h.
#include "core/matching/scan_odometry.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "core/common/random.h"
#include "tests/support/pose_matchers.h"
#include "tests/support/synthetic_hall.h"
#include "tests/support/synthetic_scan.h"

namespace dsloc {
namespace {

// A walk through the hall in steps of about a metre, turning up to 0.6 rad between two scans.
std::vector<Pose2> Walk() {
  return {{5.0, 6.0, 1.5}, {5.2, 7.0, 1.6},  {5.1, 8.1, 2.2},  {4.6, 8.8, 1.6},
          {4.7, 9.9, 1.1}, {5.3, 10.7, 1.5}, {5.3, 11.8, 1.7}, {5.1, 12.9, 1.2}};
}

// The motions the odometry reported between consecutive scans of the walk, each estimate
// given by `estimate_at` (none: against the previous scan).
template <typename EstimateAt>
void ExpectWalkFollowed(EstimateAt estimate_at, double xy, double theta) {
  const OccupancyGrid hall = SyntheticHall(0.05);
  Rng rng = Rng::Stream(4, "test/scan_odometry");
  ScanOdometry odometry(hall, Pose2{});
  const std::vector<Pose2> walk = Walk();
  Pose2 before = odometry.Next(SimulateScan(hall, walk[0], 0.01, rng), std::nullopt);
  EXPECT_THAT(before, PoseNear(Pose2{}, 1e-12, 1e-12));  // the first scan: the origin
  for (std::size_t k = 1; k < walk.size(); ++k) {
    const std::optional<Pose2> estimate = estimate_at(walk[k - 1]);
    const Pose2 now = odometry.Next(SimulateScan(hall, walk[k], 0.01, rng), estimate);
    const Pose2 expected = Between(estimate.value_or(walk[k - 1]), walk[k]);
    EXPECT_THAT(Between(before, now), PoseNear(expected, xy, theta)) << "step " << k;
    before = now;
  }
}

TEST(ScanOdometry, FollowsMetreStepsAgainstTheMapFromTheEstimate) {
  ExpectWalkFollowed([](const Pose2& truth) { return std::optional<Pose2>(truth); }, 0.1, 0.03);
}

// An estimate 0.3 m and 0.1 rad off: the motion takes it onto the scan's true pose.
TEST(ScanOdometry, TheMotionCarriesAnOffEstimateOntoTheMatch) {
  ExpectWalkFollowed(
      [](const Pose2& truth) {
        return std::optional<Pose2>(truth * Pose2{0.3, -0.2, 0.1});
      },
      0.1, 0.03);
}

TEST(ScanOdometry, FollowsMetreStepsAgainstThePreviousScanWithoutAnEstimate) {
  ExpectWalkFollowed([](const Pose2&) { return std::optional<Pose2>(); }, 0.15, 0.05);
}

// Without a map the odometry is the one from the previous scans, pose for pose; an estimate
// (which needs the map) is refused.
TEST(ScanOdometry, WithoutAMapFollowsThePreviousScanAndRefusesAnEstimate) {
  const OccupancyGrid hall = SyntheticHall(0.05);
  Rng rng = Rng::Stream(6, "test/scan_odometry");
  ScanOdometry with_map(hall, Pose2{}), without(Pose2{});
  for (const Pose2& truth : Walk()) {
    const LaserScan scan = SimulateScan(hall, truth, 0.01, rng);
    EXPECT_THAT(without.Next(scan, std::nullopt),
                PoseNear(with_map.Next(scan, std::nullopt), 0.0, 0.0));
  }
  EXPECT_THROW(without.Next(SimulateScan(hall, Walk()[0], 0.01, rng), Walk()[0]), std::logic_error);
}

TEST(ScanOdometry, AScanWithoutReturnsGivesNoMotion) {
  const OccupancyGrid hall = SyntheticHall(0.05);
  Rng rng = Rng::Stream(5, "test/scan_odometry");
  ScanOdometry odometry(hall, Pose2{});
  odometry.Next(SimulateScan(hall, {5.0, 6.0, 1.5}, 0.01, rng), std::nullopt);
  LaserScan blind = PaperScanGeometry();  // every beam "no return"
  EXPECT_THAT(odometry.Next(blind, std::nullopt), PoseNear(Pose2{}, 1e-12, 1e-12));
  EXPECT_THAT(odometry.Next(blind, Pose2{5.0, 6.0, 1.5}), PoseNear(Pose2{}, 1e-12, 1e-12));
}

TEST(ScanOdometry, RefusesWindowsAndPointCountsOutsideTheirCaps) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const ScanOdometryParams p :
       {ScanOdometryParams{0.0, 1.0, 90}, ScanOdometryParams{10.5, 1.0, 90},
        ScanOdometryParams{nan, 1.0, 90}, ScanOdometryParams{3.0, 3.2, 90},
        ScanOdometryParams{3.0, -0.1, 90}, ScanOdometryParams{3.0, 1.0, 0},
        ScanOdometryParams{3.0, 1.0, 10001}}) {
    EXPECT_THROW(ValidateScanOdometryParams(p), std::invalid_argument);
  }
  EXPECT_NO_THROW(ValidateScanOdometryParams({}));
}

}  // namespace
}  // namespace dsloc
