// Real-data checks of `dsloc map build|compare` on the eight CARMEN logs: the log's odometry vs
// registration + loop closures against the map of the corrected (reference) poses (replay:
// cli_replay_real_log_test.cc). Source: logs in DSLOC_DATASETS_DIR/carmen; core/MAPPING.md.
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <ostream>

#include "tests/support/cli_run.h"
#include "tests/tools/cli_map_json.h"

namespace dsloc {
namespace {

using testing_cli::JsonNumber;
using testing_cli::RunCli;
namespace fs = std::filesystem;

struct LogCase {
  const char* name;
  // Regression bounds: the field matcher's figures x 1.5 (ATE) and x 0.5 (F1).
  double max_ate_mean;  // m, registered trajectory vs reference poses
  double min_f1;        // registered map vs reference-pose map, within one cell
  // Where registration beats the log's odometry (measured), the test holds it to that; where it
  // does not, the test pins that (it fails the day registration beats odometry there too).
  bool beats_odometry_ate;
  bool beats_odometry_f1;
  double min_registered = 0.9;  // share of the scans whose registration was accepted
  // The poses the build keeps: "registered", or "odometry" where the odometry's map holds more
  // of its end points on occupied cells (the odometry fallback, core/MAPPING.md).
  const char* poses = "registered";
};

// Printed in CTest names (the default would print the bytes, a pointer among them).
void PrintTo(const LogCase& c, std::ostream* os) { *os << c.name; }

class RealLog : public testing::TestWithParam<LogCase> {};

TEST_P(RealLog, RegisteredMapAgainstReferenceMap) {
  const LogCase c = GetParam();
  const fs::path log =
      fs::path(DSLOC_DATASETS_DIR) / "carmen" / (std::string(c.name) + "-corrected.log.gz");
  if (!fs::exists(log)) GTEST_SKIP() << "no CARMEN log " << log;
  const std::string dir = testing::TempDir();
  const std::string ref = dir + c.name + "_ref.yaml", reg = dir + c.name + "_reg.yaml";
  const auto r1 = RunCli("map build " + log.string() + " -o " + ref + " --poses reference --json");
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  const auto r2 = RunCli("map build " + log.string() + " -o " + reg + " --json");
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  const auto cmp = RunCli("map compare " + reg + " " + ref + " --json");
  ASSERT_EQ(cmp.exit_code, 0) << cmp.err;
  const std::string odo = dir + c.name + "_odo.yaml";
  const auto r3 = RunCli("map build " + log.string() + " -o " + odo + " --no-registration --json");
  ASSERT_EQ(r3.exit_code, 0) << r3.err;
  const auto cmp_odo = RunCli("map compare " + odo + " " + ref + " --json");
  ASSERT_EQ(cmp_odo.exit_code, 0) << cmp_odo.err;
  std::cerr << c.name << " build: " << r2.out << c.name << " compare: " << cmp.out << c.name
            << " odometry: " << r3.out << c.name << " odometry compare: " << cmp_odo.out;
  // Orebro's odometry is too sparse (18 ODOM for 237 scans): its registration predicts from the
  // scans' motion; the other logs' from their odometry.
  const bool scans = std::string(c.name) == "orebro";
  EXPECT_NE(r2.out.find(scans ? "\"motion\":\"scans\"" : "\"motion\":\"odometry\""),
            std::string::npos);
  EXPECT_NE(r2.out.find("\"poses\":\"" + std::string(c.poses) + "\""), std::string::npos)
      << "expected the " << c.poses << " poses";
  const double ate = JsonNumber(r2.out, "ate_mean_m"), f1 = JsonNumber(cmp.out, "f1");
  EXPECT_LT(ate, c.max_ate_mean);
  EXPECT_GT(f1, c.min_f1);
  EXPECT_GT(JsonNumber(r2.out, "registered"), c.min_registered * JsonNumber(r2.out, "scans"));
  const double odo_ate = JsonNumber(r3.out, "ate_mean_m"), odo_f1 = JsonNumber(cmp_odo.out, "f1");
  if (c.beats_odometry_ate) {
    EXPECT_LE(ate, odo_ate);
  } else {
    EXPECT_GT(ate, odo_ate) << "pinned: registration now beats odometry here (ATE)";
  }
  if (c.beats_odometry_f1) {
    EXPECT_GE(f1, odo_f1);
  } else {
    EXPECT_LT(f1, odo_f1) << "pinned: registration now beats odometry here (F1)";
  }
}

// The bounds come from the figures in core/MAPPING.md ("Loop closure and pose graph", "Choosing
// the poses"); Freiburg 079 is pinned. The Infinite Corridor's registration is worse than its
// odometry (16.0 m ATE), and the build keeps the odometry there: equal to it, as the bar allows.
INSTANTIATE_TEST_SUITE_P(Carmen, RealLog,
                         testing::Values(LogCase{"intel", 0.27, 0.25, true, true},
                                         LogCase{"aces", 0.23, 0.28, true, true},
                                         LogCase{"freiburg-101", 0.08, 0.48, true, true},
                                         LogCase{"freiburg-079", 0.096, 0.45, false, false},
                                         LogCase{"seattle", 0.32, 0.23, true, true},
                                         LogCase{"belgioioso", 0.79, 0.21, true, true},
                                         LogCase{"orebro", 10.9, 0.038, true, true},
                                         LogCase{"infinite-corridor", 1.29, 0.066, true, true, 0.9,
                                                 "odometry"}),
                         [](const auto& test_info) {
                           std::string n = test_info.param.name;
                           for (char& ch : n) ch = ch == '-' ? '_' : ch;
                           return n;
                         });

}  // namespace
}  // namespace dsloc
