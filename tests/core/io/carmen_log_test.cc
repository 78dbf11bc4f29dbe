// Tests of the CARMEN log reader: message parsing, gzip, interpolation, malformed lines, real logs.
// Source: core/MAPPING.md; logs in DSLOC_DATASETS_DIR/carmen (README.md there).
#include "core/io/carmen_log.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "core/io/input_error.h"

namespace dsloc {
namespace {

std::string Flaser(double t, double x) {
  std::string s = "FLASER 5 1.0 2.0 80.0 0.5 3.0 ";
  s += std::to_string(x) + " 0 0.1 " + std::to_string(x) + " 0 0.1 " + std::to_string(t) +
       " host " + std::to_string(t) + "\n";
  return s;
}

const std::string kLog =
    "# comment\nPARAM robot_front_laser_max 80.0 nohost 0\n"
    "ODOM 0 0 0 0 0 0 1.0 host 1.0\n"
    "ODOM 2 0 1.0 0 0 0 3.0 host 3.0\n" +
    Flaser(2.0, 5.0) + "NEFF 12\n";

TEST(CarmenLog, ParsesFlaserWithInterpolatedOdometry) {
  const CarmenLog log = ParseCarmenLog(kLog, "inline");
  ASSERT_EQ(log.scans.size(), 1u);
  ASSERT_EQ(log.odometry.size(), 2u);
  const CarmenScan& s = log.scans[0];
  EXPECT_EQ(s.type, "FLASER");
  EXPECT_EQ(s.line, 5);
  EXPECT_DOUBLE_EQ(s.timestamp, 2.0);
  EXPECT_DOUBLE_EQ(s.laser_pose.x, 5.0);
  EXPECT_DOUBLE_EQ(s.scan.range_max, 80.0);
  ASSERT_EQ(s.scan.ranges.size(), 5u);
  EXPECT_TRUE(std::isinf(s.scan.ranges[2]));  // 80 m >= range_max: no return
  EXPECT_DOUBLE_EQ(s.scan.ranges[3], 0.5);
  EXPECT_NEAR(s.scan.angle_min, -M_PI / 2, 1e-12);
  EXPECT_NEAR(s.scan.angle_min + 4 * s.scan.angle_increment, M_PI / 2, 1e-12);  // odd count
  EXPECT_TRUE(s.has_odometry);
  EXPECT_NEAR(s.odometry.x, 1.0, 1e-12);
  EXPECT_NEAR(s.odometry.theta, 0.5, 1e-12);
  EXPECT_EQ(log.ignored_lines, 2);
}

TEST(CarmenLog, InterpolatesAngleOnShortestArc) {
  const std::vector<CarmenOdometry> o = {{0.0, {0, 0, 3.0}}, {1.0, {0, 0, -3.0}}};
  EXPECT_NEAR(std::abs(InterpolateOdometry(o, 0.5).theta), M_PI, 1e-9);
  EXPECT_DOUBLE_EQ(InterpolateOdometry(o, -1.0).theta, 3.0);
  EXPECT_DOUBLE_EQ(InterpolateOdometry(o, 9.0).theta, -3.0);
}

TEST(CarmenLog, ParsesRobotLaser1) {
  const std::string line =
      "ROBOTLASER1 0 -1.5 3.0 1.0 20 0.01 0 4 1 2 3 25 0 1.5 2.5 0.3 1.0 2.0 0.2 0 0 0 0 0 7.5 "
      "h 7.5\n";
  const CarmenLog log = ParseCarmenLog(line, "inline");
  ASSERT_EQ(log.scans.size(), 1u);
  const CarmenScan& s = log.scans[0];
  EXPECT_DOUBLE_EQ(s.scan.angle_min, -1.5);
  EXPECT_DOUBLE_EQ(s.scan.angle_increment, 1.0);
  EXPECT_TRUE(std::isinf(s.scan.ranges[3]));
  EXPECT_DOUBLE_EQ(s.laser_pose.x, 1.5);
  EXPECT_DOUBLE_EQ(s.robot_pose.x, 1.0);
  EXPECT_DOUBLE_EQ(s.timestamp, 7.5);
  EXPECT_FALSE(s.has_odometry);
}

TEST(CarmenLog, MalformedLineNamesFileAndLine) {
  const std::string bad = kLog + "FLASER 3 1.0 oops 2.0 0 0 0 0 0 0 4.0 h 4.0\n";
  try {
    ParseCarmenLog(bad, "walk.log");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("walk.log:7"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("oops"), std::string::npos) << e.what();
  }
}

TEST(CarmenLog, TruncatedAndHugeCountsNeverCrash) {
  for (const std::string& line :
       {std::string("FLASER 180 1 2 3\n"), std::string("FLASER 99999999999 1\n"),
        std::string("FLASER -3 1\n"), std::string("ODOM 1 2\n"), std::string("PARAM x\n"),
        std::string("ROBOTLASER1 0 0 0 0 0 0 0 2 1 1 9999999\n")}) {
    EXPECT_THROW(ParseCarmenLog(line, "t"), InputError) << line;
  }
}

TEST(CarmenLog, SkipsAndCountsMalformedWithFlag) {
  const std::string bad = kLog + "FLASER 3 1.0 oops\nODOM 1 2\n" + Flaser(2.5, 6.0);
  CarmenReadOptions opt;
  opt.skip_malformed = true;
  const CarmenLog log = ParseCarmenLog(bad, "t", opt);
  EXPECT_EQ(log.skipped_lines, 2);
  EXPECT_EQ(log.scans.size(), 2u);
}

std::filesystem::path WriteGz(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::path(testing::TempDir()) / name;
  gzFile f = gzopen(p.c_str(), "wb");
  gzwrite(f, text.data(), static_cast<unsigned>(text.size()));
  gzclose(f);
  return p;
}

TEST(CarmenLog, ReadsGzipDirectly) {
  const auto p = WriteGz("carmen_ok.log.gz", kLog);
  const CarmenLog log = ReadCarmenLog(p.string());
  ASSERT_EQ(log.scans.size(), 1u);
  EXPECT_NEAR(log.scans[0].odometry.x, 1.0, 1e-12);
}

TEST(CarmenLog, TruncatedGzipIsInputError) {
  std::string big;
  for (int i = 0; i < 2000; ++i) big += Flaser(i, i);
  const auto p = WriteGz("carmen_trunc.log.gz", big);
  const auto size = std::filesystem::file_size(p);
  std::filesystem::resize_file(p, size / 2);
  EXPECT_THROW(ReadCarmenLog(p.string()), InputError);
  EXPECT_THROW(ReadCarmenLog("/nonexistent/x.log"), InputError);
}

struct RealLog {
  const char* file;
  std::size_t scans;
  std::size_t odometry;  // ODOM lines less the one after each scan repeating its pose
  std::size_t beams;
  bool timestamps_usable;
  // Orebro holds 18 ODOM lines besides the pose echoes for 237 scans: its odometry jumps.
  bool dense_odometry = true;
};

TEST(CarmenLog, ReadsTheEightRealLogs) {
  const std::filesystem::path dir = std::filesystem::path(DSLOC_DATASETS_DIR) / "carmen";
  if (!std::filesystem::exists(dir)) GTEST_SKIP() << "no CARMEN logs in " << dir;
  for (const RealLog& r :
       {RealLog{"intel-corrected.log.gz", 910, 13631, 180, true},
        RealLog{"aces-corrected.log.gz", 440, 7374, 180, true},
        RealLog{"freiburg-101-corrected.log.gz", 292, 4277, 360, true},
        RealLog{"freiburg-079-corrected.log.gz", 4791, 4934, 360, true},
        RealLog{"seattle-corrected.log.gz", 241, 19070, 361, true},
        RealLog{"belgioioso-corrected.log.gz", 395, 4047, 361, false},
        RealLog{"orebro-corrected.log.gz", 237, 18, 181, false, false},
        RealLog{"infinite-corridor-corrected.log.gz", 1941, 16250, 180, false}}) {
    const CarmenLog log = ReadCarmenLog((dir / r.file).string());
    EXPECT_EQ(log.scans.size(), r.scans) << r.file;
    EXPECT_EQ(log.odometry.size(), r.odometry) << r.file;
    EXPECT_EQ(log.report.messages.at("ODOM repeating the laser pose before it").ignored,
              static_cast<int>(r.scans))
        << r.file;
    EXPECT_EQ(log.skipped_lines, 0) << r.file;
    EXPECT_EQ(log.report.timestamps.usable, r.timestamps_usable)
        << r.file << ": " << log.report.timestamps.decision;
    ASSERT_FALSE(log.scans.empty());
    EXPECT_EQ(log.scans[0].scan.ranges.size(), r.beams) << r.file;
    ASSERT_EQ(log.report.laser.size(), 1u) << r.file;
    EXPECT_NEAR(log.report.laser[0].fov_deg, 180.0, 1e-9) << r.file;
    for (std::size_t i = 1; r.dense_odometry && i < log.scans.size(); ++i) {
      // Scan timestamps are not monotonic in the Intel log (up to 0.9 s back): no order check.
      // Raw odometry between consecutive scans moves less than 1.5 m (the reference moves up
      // to 1.54 m).
      EXPECT_LT(Distance(log.scans[i].odometry, log.scans[i - 1].odometry), 1.5) << r.file;
    }
  }
}

}  // namespace
}  // namespace dsloc
