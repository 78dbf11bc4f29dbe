// A scan without a usable beam (laser blackout): prediction only, dead reckoning published (P15),
// never counted as lost; the localizer's pose returns with the scans. Source: core/LOCALIZER.md
// ("Blind scans").
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <memory>
#include <numbers>
#include <string>

#include "core/localizer/discrete_status_localizer.h"
#include "core/raycast/ray_caster.h"
#include "tests/support/known_start_localizer.h"
#include "tests/support/localizer_steps.h"
#include "tests/support/pose_matchers.h"
#include "tests/support/test_rooms.h"

namespace dsloc {
namespace {

using testing_rooms::AsymmetricRoom;
using testing_rooms::ScanFrom;

using testing_steps::Marked;

class BlindScan : public ::testing::Test {
 protected:
  BlindScan() : localizer_(Make()) {}
  DiscreteStatusLocalizer Make() {
    LocalizerParams p = testing_steps::RoomTrackingParams();
    p.lost.lost_after_updates = 5;  // a blind scan counted as lost would respread fast
    return testing_steps::KnownStartLocalizer(room_, p, 3, truth_);
  }
  // Drives 2 cm along x per scan; `scan` false: a scan of the same geometry without `ranges`.
  LocalizerStep Next(bool scan, bool nan_ranges = false) {
    truth_.x += 0.02;
    LaserScan s = ScanFrom(room_, truth_);
    if (!scan) s.ranges.clear();
    if (nan_ranges) s.ranges.assign(181, std::numeric_limits<double>::quiet_NaN());
    return localizer_.Update(truth_, s);  // odometry frame = map frame, exact odometry
  }
  OccupancyGrid room_ = AsymmetricRoom();
  Pose2 truth_{1.5, 2.0, 0.0};
  DiscreteStatusLocalizer localizer_;
};

TEST_F(BlindScan, DeadReckoningIsPublishedThroughABlackoutAndTheLocalizerReturnsAfter) {
  for (int i = 0; i < 10; ++i) Next(true);
  ASSERT_TRUE(Marked(Next(true), "P16"));
  for (int i = 0; i < 40; ++i) {
    SCOPED_TRACE("blind scan " + std::to_string(i));
    const LocalizerStep s = Next(false);
    EXPECT_TRUE(Marked(s, "P15"));
    EXPECT_TRUE(Marked(s, "P11"));
    EXPECT_TRUE(Marked(s, "P5"));
    EXPECT_FALSE(s.respread);
    ASSERT_TRUE(s.position.has_value());
    EXPECT_THAT(*s.position, PoseNear(truth_, 0.1, 0.05));  // exact odometry: dead reckoning
  }
  int back = -1;
  for (int i = 0; i < 10 && back < 0; ++i) {
    if (Marked(Next(true), "P16")) back = i;
  }
  EXPECT_GE(back, 0) << "P16 did not return within 10 scans";
}

// Tracks, then 40 blind scans while the odometry drifts (0.004 m sideways and 0.002 rad per scan:
// the dead reckoning ends 0.16 m and 4.6 deg off), then scans again. Returns the first scan after
// the blackout that publishes the localizer's pose (P16; -1: none within 20) and whether any
// scan declared the position unknown (P17).
int FirstP16AfterADriftingBlackout(bool re_registration, double max_blind_m, bool* lost) {
  const OccupancyGrid room = AsymmetricRoom();
  LocalizerParams p = testing_steps::RoomTrackingParams();
  p.lost.lost_after_updates = 5;
  p.re_registration.enabled = re_registration;
  p.re_registration.max_blind_m = max_blind_m;
  Pose2 truth{1.5, 2.0, 0.0}, odometry = truth;
  DiscreteStatusLocalizer loc = testing_steps::KnownStartLocalizer(room, p, 3, truth);
  *lost = false;
  for (int i = 0; i < 71; ++i) {
    const bool blind = i >= 11 && i < 51;
    truth.x += 0.02;
    odometry = odometry * Pose2{0.02, blind ? 0.004 : 0.0, blind ? 0.002 : 0.0};
    LaserScan scan = ScanFrom(room, truth);
    if (blind) scan.ranges.clear();
    const LocalizerStep s = loc.Update(odometry, scan);
    *lost = *lost || Marked(s, "P17");
    if (i >= 51 && Marked(s, "P16")) return i - 51;
  }
  return -1;
}

TEST(BlindScans, AfterADriftingBlackoutThePoseIsFoundAgain) {
  bool lost = true;
  const int back = FirstP16AfterADriftingBlackout(true, 6.0, &lost);
  EXPECT_GE(back, 0) << "P16 did not return within 20 scans";
  EXPECT_LE(back, 3);
  EXPECT_FALSE(lost);
  FirstP16AfterADriftingBlackout(false, 6.0, &lost);
  EXPECT_TRUE(lost) << "without the re-registration the drifted pose is lost";
}

TEST(BlindScans, AfterALongerBlackoutThanMaxBlindTheLostDetectorDecides) {
  // 0.8 m driven blind: past a 0.5 m bound the pose after it is not matched again.
  bool lost = false;
  FirstP16AfterADriftingBlackout(true, 0.5, &lost);
  EXPECT_TRUE(lost);
}

TEST_F(BlindScan, EveryReadingInvalidIsBlindToo) {
  for (int i = 0; i < 11; ++i) Next(true);
  for (int i = 0; i < 20; ++i) {
    const LocalizerStep s = Next(true, true);
    EXPECT_TRUE(Marked(s, "P15"));
    EXPECT_FALSE(s.respread);
  }
}

}  // namespace
}  // namespace dsloc
