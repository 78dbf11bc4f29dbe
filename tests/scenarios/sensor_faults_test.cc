// What each fault does to the stream the localizer receives: blackout, dropout, slip, frozen
// encoder and delay on a stream built inline. Source: scenarios/sensor_faults.h.
#include "scenarios/sensor_faults.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace dsloc {
namespace {

constexpr int kHz = 100;

FaultEvent Fault(FaultKind kind, double from, double until) {
  FaultEvent f;
  f.kind = kind;
  f.from = from;
  f.until = until;
  return f;
}

// The scan laser 0 takes at `tick`: 100 beams all reading `tick` / 100 m (the tick is visible).
ScanEvent Taken(std::int64_t tick) {
  ScanEvent e{tick, 0, {}, Pose2{0.01 * tick, 0, 0}, Pose2{0.01 * tick, 0, 0}};
  e.scan.scan = {-1.0, 0.02, 0.01, 30.0, std::vector<double>(100, 1.0 + 0.01 * tick)};
  return e;
}

// Runs ticks 1..200 with a scan every 10 ticks and the wheel odometry moving 1 cm per tick
// along x; returns every delivery.
std::vector<ScanEvent> Stream(SensorFaults& faults) {
  std::vector<ScanEvent> out;
  for (std::int64_t t = 1; t <= 200; ++t) {
    const Pose2 wheel{0.01 * t, 0.0, 0.0};
    const Pose2 odom = faults.Odometry(t, wheel);
    std::vector<ScanEvent> taken;
    if (t % 10 == 0) taken.push_back(Taken(t));
    for (ScanEvent& e : faults.Deliver(t, taken, wheel, odom)) out.push_back(std::move(e));
  }
  return out;
}

TEST(SensorFaults, WithoutFaultsEveryScanPassesUnchanged) {
  SensorFaults faults({}, kHz, 1);
  const std::vector<ScanEvent> out = Stream(faults);
  ASSERT_EQ(out.size(), 20u);
  for (const ScanEvent& e : out) {
    EXPECT_EQ(e.scan.scan.ranges, Taken(e.tick).scan.scan.ranges);
    EXPECT_DOUBLE_EQ(e.odometry_pose.x, 0.01 * e.tick);
  }
}

TEST(SensorFaults, ABlackoutDeliversScansWithoutRangesOnlyInsideItsSpan) {
  SensorFaults faults({Fault(FaultKind::kLaserBlackout, 0.5, 1.0)}, kHz, 1);
  for (const ScanEvent& e : Stream(faults)) {
    const bool inside = e.tick >= 50 && e.tick < 100;
    EXPECT_EQ(e.scan.scan.ranges.empty(), inside) << "tick " << e.tick;
    EXPECT_DOUBLE_EQ(e.scan.scan.angle_increment, 0.02);  // the geometry stays
  }
}

TEST(SensorFaults, ADropoutRemovesAboutItsFractionOfBeamsAsNoReturnAndIsSeeded) {
  FaultEvent f = Fault(FaultKind::kBeamDropout, 0.5, 1.5);
  f.fraction = 0.4;
  SensorFaults a({f}, kHz, 5), b({f}, kHz, 5), c({f}, kHz, 6);
  const auto sa = Stream(a), sb = Stream(b), sc = Stream(c);
  int dropped = 0, inside_beams = 0;
  for (std::size_t i = 0; i < sa.size(); ++i) {
    const bool inside = sa[i].tick >= 50 && sa[i].tick < 150;
    for (double r : sa[i].scan.scan.ranges) {
      if (!inside) EXPECT_TRUE(std::isfinite(r));
      if (inside) ++inside_beams;
      if (inside && r == kNoReturn) ++dropped;
    }
    EXPECT_EQ(sa[i].scan.scan.ranges, sb[i].scan.scan.ranges);  // same seed, same beams
  }
  EXPECT_NEAR(static_cast<double>(dropped) / inside_beams, 0.4, 0.05);
  bool differ = false;
  for (std::size_t i = 0; i < sa.size(); ++i)
    differ |= sa[i].scan.scan.ranges != sc[i].scan.scan.ranges;
  EXPECT_TRUE(differ) << "another seed drops other beams";
}

TEST(SensorFaults, ASlipReportsFactorTimesTheMotionOnlyOnItsTicks) {
  FaultEvent f = Fault(FaultKind::kOdometrySlip, 0.5, 1.0);
  f.factor = 3.0;
  SensorFaults faults({f}, kHz, 1);
  for (const ScanEvent& e : Stream(faults)) {
    // 50 ticks of 1 cm before, then 3 cm per tick inside [50, 100), then 1 cm again.
    const double t = static_cast<double>(e.tick);
    const double want = t < 50    ? 0.01 * t
                        : t < 100 ? 0.49 + 0.03 * (t - 49)
                                  : 1.99 + 0.01 * (t - 99);
    EXPECT_NEAR(e.odometry_pose.x, want, 1e-9) << "tick " << e.tick;
    EXPECT_DOUBLE_EQ(e.true_pose.x, 0.01 * t);  // the truth is untouched
  }
}

TEST(SensorFaults, AFrozenEncoderReportsNoMotionThenMovesOnFromWhereItStopped) {
  SensorFaults faults({Fault(FaultKind::kFrozenEncoder, 0.5, 1.0)}, kHz, 1);
  for (const ScanEvent& e : Stream(faults)) {
    const double t = static_cast<double>(e.tick);
    const double want = t < 50 ? 0.01 * t : t < 100 ? 0.49 : 0.49 + 0.01 * (t - 99);
    EXPECT_NEAR(e.odometry_pose.x, want, 1e-9) << "tick " << e.tick;
  }
}

TEST(SensorFaults, DelayedScansArriveLateWithTheOdometryOfTheirArrivalAndInOrder) {
  FaultEvent f = Fault(FaultKind::kScanDelay, 0.5, 1.0);
  f.delay = 0.25;  // 25 ticks
  SensorFaults faults({f}, kHz, 1);
  const std::vector<ScanEvent> out = Stream(faults);
  ASSERT_EQ(out.size(), 20u);  // none lost
  double last_taken = 0.0;
  for (const ScanEvent& e : out) {
    const double taken = e.scan.scan.ranges.front() - 1.0;  // 0.01 x the tick it was taken at
    EXPECT_GT(taken, last_taken);                           // no scan overtakes another
    last_taken = taken;
    const auto taken_tick = std::llround(taken * 100);
    const bool delayed = taken_tick >= 50 && taken_tick < 100;
    if (delayed) EXPECT_EQ(e.tick, taken_tick + 25);
    if (!delayed && taken_tick < 50) EXPECT_EQ(e.tick, taken_tick);
    EXPECT_DOUBLE_EQ(e.odometry_pose.x, 0.01 * e.tick);  // the odometry of the arrival
    EXPECT_DOUBLE_EQ(e.true_pose.x, 0.01 * e.tick);
  }
  // The scans taken at 100 and 110 wait behind the one taken at 90 (due at 115).
  EXPECT_EQ(out[8].tick, 115);
  EXPECT_EQ(out[9].tick, 115);
  EXPECT_EQ(out[10].tick, 115);
  EXPECT_EQ(out[11].tick, 120);
}

}  // namespace
}  // namespace dsloc
