// Re-registration of a published estimate: its parts, and the localizer through a frozen
// encoder and a wheel slip. Source: core/localizer/re_registration.h, core/LOCALIZER.md
// ("Re-registration").
#include "core/localizer/re_registration.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "core/localizer/discrete_status_localizer.h"
#include "tests/support/known_start_localizer.h"
#include "tests/support/localizer_steps.h"
#include "tests/support/pose_matchers.h"
#include "tests/support/test_rooms.h"

namespace dsloc {
namespace {

using ::testing::HasSubstr;
using testing_rooms::AsymmetricRoom;
using testing_rooms::ScanFrom;

// A published pose this far off is wrong (the bench's published_error bound).
constexpr double kWrong = 0.5;  // m

using testing_steps::Marked;

TEST(ReRegistration, RejectsOutOfRangeAndNonFiniteValuesNamingTheKey) {
  const auto message = [](ReRegistrationParams p) {
    try {
      ValidateReRegistrationParams(p);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message({}), "accepted");
  ReRegistrationParams p;
  p.gain = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THAT(message(p), HasSubstr("gain"));
  p = {};
  p.below_reliability = 101.0;
  EXPECT_THAT(message(p), HasSubstr("below_reliability"));
  p = {};
  p.window_xy = -0.1;
  EXPECT_THAT(message(p), HasSubstr("window_xy"));
  p = {};
  p.fault_scans = -1;
  EXPECT_THAT(message(p), HasSubstr("fault_scans"));
  p = {};
  p.after_dynamic_scans = 100001;
  EXPECT_THAT(message(p), HasSubstr("after_dynamic_scans"));
}

TEST(ReRegistration, CarriedMovesTheEstimateOntoTheMatchAndKeepsTheCloudsShape) {
  const SampleSet cloud = {{{1.0, 2.0, 0.1}, 0.25}, {{1.2, 1.9, 0.0}, 0.75}};
  const Pose2 from{1.0, 2.0, 0.1}, to{1.5, 2.5, 0.3};
  const SampleSet moved = Carried(cloud, from, to);
  EXPECT_THAT(moved[0].pose, PoseNear(to, 1e-12, 1e-12));
  EXPECT_NEAR(Distance(moved[0].pose, moved[1].pose), Distance(cloud[0].pose, cloud[1].pose),
              1e-12);
  EXPECT_DOUBLE_EQ(moved[1].weight, 0.75);
}

TEST(ReRegistration, SupersedesByTheGainAndWhileMovingOnlyFarEnoughOrInAFault) {
  const ReRegistrationParams p;  // gain 10 points, 0.25 m while moving
  EXPECT_TRUE(Supersedes({80.0, 70.0, 0.3, false, false, false}, p));
  EXPECT_FALSE(Supersedes({79.9, 70.0, 0.3, false, false, false}, p)) << "below the gain";
  EXPECT_FALSE(Supersedes({95.0, 70.0, 0.2, false, false, false}, p)) << "near: the update's";
  EXPECT_TRUE(Supersedes({95.0, 70.0, 0.05, true, false, false}, p)) << "still: any offset";
  EXPECT_FALSE(Supersedes({95.0, 45.0, 0.2, false, true, false}, p)) << "dynamic, no fault seen";
  EXPECT_FALSE(Supersedes({95.0, 70.0, 0.2, false, false, true}, p)) << "fault seen, static";
  EXPECT_TRUE(Supersedes({95.0, 45.0, 0.2, false, true, true}, p)) << "dynamic in a fault";
  EXPECT_FALSE(Supersedes({50.0, 45.0, 0.3, false, true, true}, p)) << "in a fault, no gain";
}

TEST(ReRegistration, StillIsNoReportedMotion) {
  EXPECT_TRUE(Still({0.0005, 0.0, 0.0005}));
  EXPECT_FALSE(Still({0.002, 0.0, 0.0}));
  EXPECT_FALSE(Still({0.0, 0.0, 0.002}));
}

// Drives 4 cm along x per scan from a known start while the odometry reports `factor` x that
// motion over scans 10-29 (0: a frozen encoder, 3: wheels spinning); returns the worst error of a
// published pose (P16) and whether P16 was left after the start.
double WorstPublishedError(double factor, bool re_registration, bool* left_p16) {
  const OccupancyGrid room = AsymmetricRoom();
  LocalizerParams p = testing_steps::RoomTrackingParams();
  p.re_registration.enabled = re_registration;
  Pose2 truth{1.5, 2.0, 0.0}, odometry = truth;
  DiscreteStatusLocalizer loc = testing_steps::KnownStartLocalizer(room, p, 11, truth);
  double worst = 0.0;
  *left_p16 = false;
  for (int i = 0; i < 50; ++i) {
    const bool faulty = i >= 10 && i < 30;
    truth.x += 0.04;
    odometry.x += faulty ? factor * 0.04 : 0.04;
    const LocalizerStep s = loc.Update(odometry, ScanFrom(room, truth));
    if (i > 10 && !Marked(s, "P16")) *left_p16 = true;
    if (Marked(s, "P16") && s.position) worst = std::max(worst, Distance(*s.position, truth));
  }
  return worst;
}

TEST(ReRegistration, TheLocalizerFollowsTheRobotThroughAFrozenEncoder) {
  bool left = false;
  EXPECT_LT(WorstPublishedError(0.0, true, &left), kWrong);
  EXPECT_FALSE(left);
  EXPECT_GT(WorstPublishedError(0.0, false, &left), kWrong) << "without it the estimate stays";
}

TEST(ReRegistration, TheLocalizerFollowsTheRobotThroughAWheelSlip) {
  bool left = false;
  EXPECT_LT(WorstPublishedError(3.0, true, &left), kWrong);
  EXPECT_FALSE(left);
  EXPECT_GT(WorstPublishedError(3.0, false, &left), kWrong) << "without it the estimate runs ahead";
}

}  // namespace
}  // namespace dsloc
