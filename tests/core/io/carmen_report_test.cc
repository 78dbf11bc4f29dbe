// Tests of what the CARMEN reader reports and decides: message counts, PARAMs used and
// overridden, the field of view against beams and resolution (radians recognised, disagreement
// refused), unusable timestamps replaced by message order, a maximum-range PARAM below readings,
// odometry too sparse to predict the motion.
// Source: core/io/carmen_report.h; CARMEN logger formats.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "core/io/carmen_log.h"
#include "core/io/input_error.h"

namespace dsloc {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// FLASER of `n` beams all reading `r` m (or `readings` when given) at pose (x, 0, 0), time t.
std::string Flaser(int n, double x, const std::string& t, const std::string& readings = "") {
  std::string s = "FLASER " + std::to_string(n);
  if (readings.empty()) {
    for (int i = 0; i < n; ++i) s += " 2.0";
  } else {
    s += " " + readings;
  }
  const std::string pose = std::to_string(x) + " 0 0";
  return s + " " + pose + " " + pose + " " + t + " host " + t + "\n";
}

std::string Odom(double x, const std::string& t) {
  return "ODOM " + std::to_string(x) + " 0 0 0 0 0 " + t + " host " + t + "\n";
}

bool HasWarning(const CarmenReadReport& r, const std::string& part) {
  for (const std::string& w : r.warnings) {
    if (w.find(part) != std::string::npos) return true;
  }
  return false;
}

std::string ErrorOf(const std::string& text, const CarmenReadOptions& o = {}) {
  try {
    ParseCarmenLog(text, "t.log", o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(CarmenReport, RadianFieldOfViewAgreeingWithBeamsIsReadAsRadians) {
  const std::string log =
      "PARAM laser_front_laser_fov 3.14159 nohost 0\n"
      "PARAM laser_front_laser_resolution 0.5 nohost 0\n" +
      Flaser(361, 0.0, "1.0");
  const CarmenLog l = ParseCarmenLog(log, "t.log");
  ASSERT_EQ(l.scans.size(), 1u);
  EXPECT_NEAR(l.scans[0].scan.angle_min, -90.0 * kDeg, 1e-4);
  EXPECT_NEAR(l.scans[0].scan.angle_increment, 0.5 * kDeg, 1e-12);
  ASSERT_EQ(l.report.laser.size(), 1u);
  EXPECT_NEAR(l.report.laser[0].fov_deg, 180.0, 1e-3);
  EXPECT_TRUE(HasWarning(l.report, "read as radians")) << l.report.laser[0].decision;
  ASSERT_EQ(l.report.overrides.size(), 1u);
  EXPECT_EQ(l.report.overrides[0].what, "field of view");
}

TEST(CarmenReport, RadianFieldOfViewWithoutResolutionSpreadsTheBeams) {
  const CarmenLog l =
      ParseCarmenLog("PARAM laser_front_laser_fov 3.14159 nohost 0\n" + Flaser(181, 0, "1"), "t");
  EXPECT_NEAR(l.scans[0].scan.angle_increment, 1.0 * kDeg, 1e-5);
  EXPECT_TRUE(HasWarning(l.report, "read as radians"));
}

TEST(CarmenReport, DegreeFieldOfViewAgreeingWithBeamsIsKept) {
  const CarmenLog l = ParseCarmenLog(
      "PARAM laser_front_laser_fov 180 nohost 0\n"
      "PARAM laser_front_laser_resolution 0.5 nohost 0\n" +
          Flaser(360, 0, "1"),
      "t");
  EXPECT_NEAR(l.report.laser[0].fov_deg, 180.0, 1e-12);
  EXPECT_TRUE(l.report.warnings.empty());
  EXPECT_TRUE(l.report.overrides.empty());
}

TEST(CarmenReport, FieldOfViewDisagreeingWithBeamsIsRefusedWithLineAndParam) {
  const std::string log =
      "PARAM laser_front_laser_resolution 0.5 nohost 0\n"
      "PARAM laser_front_laser_fov 90 nohost 0\n" +
      Flaser(361, 0, "1");
  const std::string e = ErrorOf(log);
  EXPECT_NE(e.find("t.log:2: PARAM laser_front_laser_fov 90 disagrees with 361 beams"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("laser_front_laser_resolution 0.5 (line 1)"), std::string::npos) << e;
  EXPECT_NE(e.find("--fov"), std::string::npos) << e;
}

TEST(CarmenReport, FovOverrideDecidesAndRecordsWhatItReplaced) {
  const std::string log =
      "PARAM laser_front_laser_resolution 0.5 nohost 0\n"
      "PARAM laser_front_laser_fov 90 nohost 0\n" +
      Flaser(361, 0, "1");
  CarmenReadOptions o;
  o.fov = std::numbers::pi;
  const CarmenLog l = ParseCarmenLog(log, "t", o);
  EXPECT_NEAR(l.scans[0].scan.angle_min, -90.0 * kDeg, 1e-12);
  EXPECT_NEAR(l.scans[0].scan.angle_increment, 0.5 * kDeg, 1e-12);
  ASSERT_EQ(l.report.overrides.size(), 1u);
  EXPECT_EQ(l.report.overrides[0].from, "PARAM laser_front_laser_fov 90 (line 2)");
  o.fov = 90.0 * kDeg;  // now the resolution disagrees: recomputed from the override
  const CarmenLog k = ParseCarmenLog(log, "t", o);
  EXPECT_NEAR(k.scans[0].scan.angle_increment, 0.25 * kDeg, 1e-12);
  EXPECT_TRUE(HasWarning(k.report, "resolution from --fov"));
}

TEST(CarmenReport, FieldOfViewBeyondAFullTurnIsRefused) {
  const std::string e = ErrorOf("PARAM laser_front_laser_fov 400 nohost 0\n" + Flaser(5, 0, "1"));
  EXPECT_NE(e.find("t.log:1: PARAM laser_front_laser_fov: expected a field of view in (0, 360]"),
            std::string::npos)
      << e;
}

TEST(CarmenReport, ResolutionSpanningMoreThanATurnIsRefused) {
  const std::string e =
      ErrorOf("PARAM laser_front_laser_resolution 2 nohost 0\n" + Flaser(361, 0, "1"));
  EXPECT_NE(e.find("t.log:1: PARAM laser_front_laser_resolution 2"), std::string::npos) << e;
}

TEST(CarmenReport, CoarseTimestampsAreReplacedByMessageOrder) {
  // Six significant digits: two distinct times for four scans and their odometry.
  std::string log;
  const char* t[] = {"1.01893e+09", "1.01893e+09", "1.01894e+09", "1.01894e+09"};
  for (int i = 0; i < 4; ++i) log += Odom(10.0 * i, t[i]) + Flaser(5, 0.1 * i, t[i]);
  const CarmenLog l = ParseCarmenLog(log, "t");
  EXPECT_FALSE(l.report.timestamps.usable);
  EXPECT_NE(l.report.timestamps.decision.find("too coarse"), std::string::npos)
      << l.report.timestamps.decision;
  EXPECT_TRUE(HasWarning(l.report, "replaced by message order"));
  for (int i = 0; i < 4; ++i) {
    EXPECT_DOUBLE_EQ(l.scans[static_cast<std::size_t>(i)].timestamp, i);
    // Each scan goes with the odometry logged just before it.
    EXPECT_NEAR(l.scans[static_cast<std::size_t>(i)].odometry.x, 10.0 * i, 1e-12);
  }
}

TEST(CarmenReport, ConstantAndZeroTimestampsAreReplacedByMessageOrder) {
  for (const std::string t : {"0", "5.5"}) {
    std::string log;
    for (int i = 0; i < 3; ++i) log += Odom(i, t) + Odom(i + 0.5, t) + Flaser(5, i, t);
    const CarmenLog l = ParseCarmenLog(log, "t");
    EXPECT_FALSE(l.report.timestamps.usable) << t;
    EXPECT_NE(l.report.timestamps.decision.find(t == "0" ? "at time 0" : "at one time 5.5"),
              std::string::npos)
        << l.report.timestamps.decision;
    EXPECT_NEAR(l.scans[2].odometry.x, 2.5, 1e-12);
  }
}

TEST(CarmenReport, TimestampsGoingBackAreReplacedAndAFewAreTolerated) {
  std::string back;
  for (int i = 0; i < 4; ++i)
    back += Odom(i, std::to_string(10 - i)) + Flaser(5, i, std::to_string(10 - i));
  const CarmenLog b = ParseCarmenLog(back, "t");
  EXPECT_FALSE(b.report.timestamps.usable);
  EXPECT_NE(b.report.timestamps.decision.find("not increasing"), std::string::npos)
      << b.report.timestamps.decision;
  std::string jitter;  // one step back in 200 scans: timestamps kept, odometry sorted
  for (int i = 0; i < 200; ++i) {
    const std::string t = std::to_string(i == 100 ? 98.5 : i);
    jitter += Odom(i, t) + Flaser(5, i, t);
  }
  const CarmenLog j = ParseCarmenLog(jitter, "t");
  EXPECT_TRUE(j.report.timestamps.usable) << j.report.timestamps.decision;
  EXPECT_EQ(j.report.timestamps.scans_not_increasing, 1);
  EXPECT_DOUBLE_EQ(j.scans[150].timestamp, 150.0);
}

TEST(CarmenReport, SubnormalTimestampIsANumber) {
  const std::string log = Odom(0, "0") + Odom(1, "5.45506e-312") + Odom(2, "2") + Flaser(5, 0, "1");
  const CarmenLog l = ParseCarmenLog(log, "t");
  ASSERT_EQ(l.odometry.size(), 3u);
  EXPECT_GT(l.odometry[1].timestamp, 0.0);
  EXPECT_LT(l.odometry[1].timestamp, 1e-300);
  EXPECT_NE(ErrorOf(Odom(0, "1e999") + Flaser(5, 0, "1")).find("timestamp is not a number"),
            std::string::npos);
}

TEST(CarmenReport, RangeParamBelowReadingsKeepsThemUnlessAsked) {
  const std::string log =
      "PARAM robot_front_laser_max 10 nohost 0\n" + Flaser(5, 0, "1", "5 10 12 25 25");
  const CarmenLog kept = ParseCarmenLog(log, "t");
  const CarmenRangeReport& r = kept.report.range;
  EXPECT_EQ(r.readings_above_param, 3);
  EXPECT_DOUBLE_EQ(r.range_max_m, 25.0);
  EXPECT_EQ(r.no_return, 2);
  EXPECT_DOUBLE_EQ(kept.scans[0].scan.ranges[2], 12.0);
  EXPECT_DOUBLE_EQ(kept.scans[0].scan.ranges[1], 10.0);
  EXPECT_TRUE(std::isinf(kept.scans[0].scan.ranges[3]));
  EXPECT_TRUE(HasWarning(kept.report, "robot_front_laser_max 10 (line 1) is below 3 of the 5"));
  CarmenReadOptions clip;
  clip.clip_to_range_param = true;
  const CarmenLog clipped = ParseCarmenLog(log, "t", clip);
  EXPECT_DOUBLE_EQ(clipped.report.range.range_max_m, 10.0);
  EXPECT_EQ(clipped.report.range.no_return, 4);
  EXPECT_TRUE(std::isinf(clipped.scans[0].scan.ranges[2]));
  CarmenReadOptions given;
  given.range_max = 20.0;
  const CarmenLog over = ParseCarmenLog(log, "t", given);
  EXPECT_DOUBLE_EQ(over.scans[0].scan.range_max, 20.0);
  EXPECT_DOUBLE_EQ(over.scans[0].scan.ranges[2], 12.0);
  EXPECT_EQ(over.report.range.no_return, 2);
  ASSERT_EQ(over.report.overrides.size(), 1u);
  EXPECT_EQ(over.report.overrides[0].to, "20 m (--max-range)");
}

TEST(CarmenReport, CountsEveryMessageTypeReadSkippedAndIgnored) {
  const std::string log =
      "# header\n\nNEFF 30\nNEFF 29.5\nFOO 1 2 3\nSYNC x\n"
      "PARAM robot_use_laser on nohost 0\n"
      "PARAM robot_front_laser_max 80 nohost 0\n" +
      Odom(0, "0.5") + Flaser(5, 0, "1") + "RLASER 3 1 2\n" + Flaser(5, 1, "2");
  CarmenReadOptions o;
  o.skip_malformed = true;
  const CarmenLog l = ParseCarmenLog(log, "t", o);
  const auto& m = l.report.messages;
  EXPECT_EQ(m.at("NEFF").ignored, 2);
  EXPECT_EQ(m.at("FOO").ignored, 1);
  EXPECT_EQ(m.at("SYNC").ignored, 1);
  EXPECT_EQ(m.at("#").ignored, 1);
  EXPECT_EQ(m.at("").ignored, 1);
  EXPECT_EQ(m.at("PARAM").read, 1);
  EXPECT_EQ(m.at("PARAM").ignored, 1);
  EXPECT_EQ(m.at("FLASER").read, 2);
  EXPECT_EQ(m.at("ODOM").read, 1);
  EXPECT_EQ(m.at("RLASER").skipped, 1);
  ASSERT_EQ(l.report.params_used.size(), 1u);
  EXPECT_EQ(l.report.params_used[0].name, "robot_front_laser_max");
  EXPECT_EQ(l.report.params_used[0].line, 8);
}

TEST(CarmenReport, OdometryRepeatingTheLaserPoseIsIgnoredAndCounted) {
  // Corrected logs write the scan's corrected pose again as an ODOM right after the scan.
  const std::string log =
      Odom(0, "0.5") + Flaser(5, 3.0, "1") + Odom(3.0, "0") + Odom(1, "1.5") + Flaser(5, 4.0, "2");
  const CarmenLog l = ParseCarmenLog(log, "t");
  EXPECT_EQ(l.odometry.size(), 2u);
  EXPECT_EQ(l.report.messages.at("ODOM").ignored, 1);
  EXPECT_EQ(l.report.messages.at("ODOM repeating the laser pose before it").ignored, 1);
  EXPECT_NEAR(l.scans[0].odometry.x, 0.5, 1e-12);  // halfway from 0 (t 0.5) to 1 (t 1.5)
}

// Two ODOM messages for ten scans cannot give each scan a motion of its own: reported unusable
// (replay then takes the motion from the scans); one per scan, or none at all, is usable.
TEST(CarmenReport, OdometryFewerThanHalfTheScansIsReportedUnusable) {
  std::string sparse, dense, none;
  for (int i = 0; i < 10; ++i) {
    const std::string t = std::to_string(i + 1) + ".0", scan = Flaser(181, 0.1 * i, t);
    sparse += scan + (i % 5 == 0 ? Odom(0.1 * i + 0.01, t) : "");
    dense += scan + Odom(0.1 * i + 0.01, t);
    none += scan;
  }
  const CarmenOdometryReport s = ParseCarmenLog(sparse, "t.log").report.odometry;
  EXPECT_FALSE(s.usable);
  EXPECT_EQ(s.messages, 2);
  EXPECT_EQ(s.scans, 10);
  EXPECT_TRUE(HasWarning(ParseCarmenLog(sparse, "t.log").report, "2 ODOM messages for 10 scans"));
  EXPECT_TRUE(ParseCarmenLog(dense, "t.log").report.odometry.usable);
  const CarmenOdometryReport n = ParseCarmenLog(none, "t.log").report.odometry;
  EXPECT_TRUE(n.usable);
  EXPECT_NE(n.decision.find("no ODOM messages"), std::string::npos) << n.decision;
}

TEST(CarmenReport, ALaterParamOverridesAnEarlierOneAndIsReported) {
  const std::string log =
      "PARAM robot_frontlaser_offset 0.0 nohost 0\n"
      "PARAM robot_frontlaser_offset -0.04 nohost 0\n" +
      Flaser(5, 0, "1");
  const CarmenLog l = ParseCarmenLog(log, "t");
  EXPECT_DOUBLE_EQ(l.front_laser_offset, -0.04);
  ASSERT_EQ(l.report.overrides.size(), 1u);
  EXPECT_EQ(l.report.overrides[0].from, "PARAM robot_frontlaser_offset 0.0 (line 1)");
  EXPECT_EQ(l.report.overrides[0].to, "-0.04 (PARAM, line 2)");
  EXPECT_DOUBLE_EQ(l.laser_mount.x, 0.0);  // recorded, not applied
  CarmenReadOptions o;
  o.laser_offset = 0.25;
  const CarmenLog a = ParseCarmenLog(log, "t", o);
  EXPECT_DOUBLE_EQ(a.laser_mount.x, 0.25);
  EXPECT_EQ(a.report.overrides.back().to, "0.25 m (--laser-offset)");
}

}  // namespace
}  // namespace dsloc
