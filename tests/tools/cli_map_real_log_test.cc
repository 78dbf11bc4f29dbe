// Real-data checks of `dsloc map build|compare` and `dsloc replay` on the three CARMEN logs: raw
// odometry + registration against the map of the corrected (reference) poses. Label `long`.
// Source: logs in DSLOC_DATASETS_DIR/carmen (Intel, ACES, Freiburg 101).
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
  // Where registration beats the raw odometry (measured), the test holds it to that.
  bool beats_odometry_ate;
  bool beats_odometry_f1;
  // Replay bounds (measured x 1.5, fraction x 0.5): the localizer's published pose.
  double max_first_p16_s;   // s from the first scan
  double max_p16_error;     // m, mean while P16
  double min_p16_fraction;  // of the scans spent in P16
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
  const double ate = JsonNumber(r2.out, "ate_mean_m"), f1 = JsonNumber(cmp.out, "f1");
  EXPECT_LT(ate, c.max_ate_mean);
  EXPECT_GT(f1, c.min_f1);
  EXPECT_GT(JsonNumber(r2.out, "registered"), 0.9 * JsonNumber(r2.out, "scans"));
  if (c.beats_odometry_ate) {
    EXPECT_LT(ate, JsonNumber(r3.out, "ate_mean_m"));
  }
  if (c.beats_odometry_f1) {
    EXPECT_GT(f1, JsonNumber(cmp_odo.out, "f1"));
  }
}

// `dsloc replay` of the log on its reference map from an unknown start, with the shipped
// scenarios/replay/carmen_logs.yaml parameters: time to the first P16 and the error while P16.
TEST_P(RealLog, ReplayFromAnUnknownStartOnTheReferenceMap) {
  const LogCase c = GetParam();
  const fs::path log =
      fs::path(DSLOC_DATASETS_DIR) / "carmen" / (std::string(c.name) + "-corrected.log.gz");
  if (!fs::exists(log)) GTEST_SKIP() << "no CARMEN log " << log;
  const std::string ref = testing::TempDir() + c.name + "_replay_ref.yaml";
  const auto r1 = RunCli("map build " + log.string() + " -o " + ref + " --poses reference --json");
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  const std::string params = std::string(DSLOC_SOURCE_DIR) + "/scenarios/replay/carmen_logs.yaml";
  const auto r = RunCli("replay " + log.string() + " --map " + ref + " --localization " + params +
                        " --json --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::cerr << c.name << " replay: " << r.out.substr(0, r.out.find("\"timeline\"")) << "\n";
  EXPECT_LT(JsonNumber(r.out, "first_p16_s"), c.max_first_p16_s);
  const std::size_t in16 = r.out.find("\"error_in_p16\"");
  ASSERT_NE(in16, std::string::npos);
  const std::string tail = r.out.substr(in16);
  EXPECT_LT(JsonNumber(tail, "mean"), c.max_p16_error);
  EXPECT_GT(JsonNumber(tail, "count"), c.min_p16_fraction * JsonNumber(r.out, "scans"));
}

// Measured ATE mean / F1, registered vs raw odometry: Freiburg 0.093 m / 0.700 vs 0.088 m /
// 0.537 (this log's odometry is as good as registration without loop closure); ACES 0.161 m /
// 0.526 vs 0.537 m / 0.146; Intel 0.243 m / 0.393 vs 1.316 m / 0.126.
INSTANTIATE_TEST_SUITE_P(
    Carmen, RealLog,
    // Replay (scenarios/replay/carmen_logs.yaml): first P16 after 41.4 / 63.6 / 116.3 s; error
    // while P16 mean 0.178 / 0.265 / 0.112 m over 96/292, 192/440 and 444/910 scans (the bounds
    // were set from the figures before the estimate fix: 46.4 / 61.0 / 123.5 s, 0.222 / 0.254 /
    // 0.106 m, 74, 104 and 270 scans).
    testing::Values(LogCase{"freiburg-101", 0.14, 0.35, false, true, 70.0, 0.33, 0.125},
                    LogCase{"aces", 0.24, 0.26, true, true, 92.0, 0.38, 0.115},
                    LogCase{"intel", 0.365, 0.2, true, true, 185.0, 0.16, 0.145}),
    [](const auto& test_info) {
      std::string n = test_info.param.name;
      for (char& ch : n) ch = ch == '-' ? '_' : ch;
      return n;
    });

}  // namespace
}  // namespace dsloc
