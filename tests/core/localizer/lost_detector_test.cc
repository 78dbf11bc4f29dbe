// Tests of the lost detector: consecutive lost and stalled scans, the two limits, reset, params.
// Source: core/localizer/lost_detector.h, core/LOCALIZER.md ("Lost detector").
#include "core/localizer/lost_detector.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace dsloc {
namespace {

constexpr LostEvidence kTrackingWell{true, false, true, false, 0.0};     // P5, P7, P3
constexpr LostEvidence kUnreliableStatic{true, true, true, false, 0.0};  // P5, P8, P3
constexpr LostEvidence kStalled{true, true, false, true, 0.0};           // P5, P8, P4, P11

LostEvidence WithLonger(LostEvidence e, double percent) {
  e.long_percent = percent;
  return e;
}

TEST(LostDetector, RespreadsAfterLostAfterUpdatesConsecutiveLostScans) {
  LostDetector d({3, 0, 10.0, 20.0});
  EXPECT_FALSE(d.Observe(kUnreliableStatic));
  EXPECT_FALSE(d.Observe(kUnreliableStatic));
  EXPECT_EQ(d.lost_scans(), 2);
  EXPECT_TRUE(d.Observe(kUnreliableStatic));
  d.Reset();
  EXPECT_EQ(d.lost_scans(), 0);
  EXPECT_FALSE(d.Observe(kUnreliableStatic));
}

TEST(LostDetector, AScanThatIsNotLostRestartsTheCount) {
  LostDetector d({2, 0, 10.0, 20.0});
  EXPECT_FALSE(d.Observe(kUnreliableStatic));
  EXPECT_FALSE(d.Observe(kTrackingWell));
  EXPECT_EQ(d.lost_scans(), 0);
  EXPECT_FALSE(d.Observe(kUnreliableStatic));
  EXPECT_TRUE(d.Observe(kUnreliableStatic));
}

TEST(LostDetector, WhichScansCountAsLost) {
  const LostDetectorParams p{1, 0, 10.0, 20.0};
  const auto lost = [&p](const LostEvidence& e) { return LostDetector(p).Observe(e); };
  EXPECT_TRUE(lost(kUnreliableStatic));  // unreliable and static
  EXPECT_FALSE(lost(kTrackingWell));
  // Unreliable in a dynamic scene: lost only when inconsistent (> 10 % longer beams).
  const LostEvidence dynamic{true, true, false, false, 0.0};
  EXPECT_FALSE(lost(dynamic));
  EXPECT_FALSE(lost(WithLonger(dynamic, 10.0)));
  EXPECT_TRUE(lost(WithLonger(dynamic, 10.5)));
  // Reliable: lost only when very inconsistent (> 20 % longer beams).
  EXPECT_FALSE(lost(WithLonger(kTrackingWell, 20.0)));
  EXPECT_TRUE(lost(WithLonger(kTrackingWell, 20.5)));
  // Global positioning (P6) is never lost.
  EXPECT_FALSE(lost(WithLonger({false, true, true, true, 0.0}, 90.0)));
}

TEST(LostDetector, StalledSkippingRespreadsAfterLostAfterSkippedScans) {
  LostDetector d({0, 4, 10.0, 20.0});  // the lost count is disabled
  for (int i = 1; i < 4; ++i) {
    EXPECT_FALSE(d.Observe(kStalled)) << i;
    EXPECT_EQ(d.stalled_scans(), i);
  }
  EXPECT_TRUE(d.Observe(kStalled));
  d.Reset();
  EXPECT_EQ(d.stalled_scans(), 0);
  EXPECT_FALSE(d.Observe(kStalled));
  EXPECT_FALSE(d.Observe({true, true, false, false, 0.0}));  // updating again: restarts
  EXPECT_EQ(d.stalled_scans(), 0);
  EXPECT_FALSE(d.Observe({true, false, false, true, 0.0}));  // reliable: not stalled
  EXPECT_EQ(d.stalled_scans(), 0);
}

TEST(LostDetector, ZeroLimitsDisableBoth) {
  LostDetector d({0, 0, 10.0, 20.0});
  for (int i = 0; i < 1000; ++i) {
    EXPECT_FALSE(d.Observe(WithLonger(kStalled, 50.0)));
  }
  EXPECT_EQ(d.lost_scans(), 1000);
  EXPECT_EQ(d.stalled_scans(), 1000);
}

TEST(LostDetector, DefaultsAreTheLocalizers) {
  const LostDetectorParams p;
  EXPECT_EQ(p.lost_after_updates, 15);
  EXPECT_EQ(p.lost_after_skipped_scans, 250);
  EXPECT_EQ(p.inconsistent_long_percent, 10.0);
  EXPECT_EQ(p.lost_long_percent, 20.0);
}

TEST(LostDetector, OutOfRangeParametersAreRejected) {
  EXPECT_THROW(LostDetector({-1, 0, 10.0, 20.0}), std::invalid_argument);
  EXPECT_THROW(LostDetector({0, -1, 10.0, 20.0}), std::invalid_argument);
  EXPECT_THROW(LostDetector({0, 0, -1.0, 20.0}), std::invalid_argument);
  EXPECT_THROW(LostDetector({0, 0, 10.0, 101.0}), std::invalid_argument);
  EXPECT_NO_THROW(LostDetector({0, 0, 0.0, 100.0}));
}

}  // namespace
}  // namespace dsloc
