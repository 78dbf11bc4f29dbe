// Augmented MCL's random samples only while the net is not tracking (P5 and P7).
// Source: core/LOCALIZER.md ("Random samples while tracking"); Thrun et al., PR Table 8.3.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "core/filter/sample_variance.h"
#include "core/localizer/discrete_status_localizer.h"
#include "tests/support/known_start_localizer.h"
#include "tests/support/localizer_steps.h"
#include "tests/support/test_rooms.h"

namespace dsloc {
namespace {

using testing_rooms::AsymmetricRoom;
using testing_rooms::ScanFrom;

using testing_steps::Marked;

LocalizerParams AugmentedParams() {
  LocalizerParams p = testing_steps::RoomTrackingParams();
  p.augmented_alpha_slow = 0.01;
  p.augmented_alpha_fast = 0.2;
  p.resample_ess_fraction = 1.0;  // resample (and so draw random samples) at every update
  return p;
}

// Tracking from a known start; from the 20th scan on every third beam has no return (the
// average similarity falls as if the robot were lost). The estimate stays reliable, so no random
// sample joins: the samples stay around it.
TEST(RandomSamples, NoneJoinWhileTheEstimateTracksAndReturnsGoMissing) {
  const OccupancyGrid room = AsymmetricRoom();
  Pose2 truth{1.5, 2.0, 0.0};
  LocalizerParams p = AugmentedParams();
  p.lost.lost_after_updates = 0;  // a third of the beams read through walls: not lost here
  DiscreteStatusLocalizer localizer = testing_steps::KnownStartLocalizer(room, p, 5, truth);
  int tracking = 0;
  for (int i = 0; i < 80; ++i) {
    truth.x += 0.02;
    LaserScan s = ScanFrom(room, truth);
    if (i >= 20) {
      for (std::size_t j = 0; j < s.ranges.size(); j += 3) s.ranges[j] = kNoReturn;
    }
    const LocalizerStep step = localizer.Update(truth, s);
    if (i < 20 || !Marked(step, "P5") || !Marked(step, "P7")) continue;
    ++tracking;
    SCOPED_TRACE("scan " + std::to_string(i));
    EXPECT_LT(SampleVariance(localizer.samples()), 0.05);
    ASSERT_TRUE(step.position.has_value());
    EXPECT_LT(Distance(*step.position, truth), 0.1);
  }
  EXPECT_GT(tracking, 40);
}

}  // namespace
}  // namespace dsloc
