// Real-data checks of `dsloc map build|compare` on three CARMEN logs: raw odometry + registration
// against the map of the corrected (reference) poses (replay: cli_replay_real_log_test.cc).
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

// Measured ATE mean / F1, registered vs raw odometry: Freiburg 0.093 m / 0.700 vs 0.088 m /
// 0.537 (this log's odometry is as good as registration without loop closure); ACES 0.161 m /
// 0.526 vs 0.537 m / 0.146; Intel 0.243 m / 0.393 vs 1.316 m / 0.126.
INSTANTIATE_TEST_SUITE_P(Carmen, RealLog,
                         testing::Values(LogCase{"freiburg-101", 0.14, 0.35, false, true},
                                         LogCase{"aces", 0.24, 0.26, true, true},
                                         LogCase{"intel", 0.365, 0.2, true, true}),
                         [](const auto& test_info) {
                           std::string n = test_info.param.name;
                           for (char& ch : n) ch = ch == '-' ? '_' : ch;
                           return n;
                         });

}  // namespace
}  // namespace dsloc
