// Real-data checks of `dsloc map build|compare` and `dsloc replay` on the three CARMEN logs: raw
// odometry + registration against the map of the corrected (reference) poses. Label `long`.
// Source: dsloc issue 5; logs in DSLOC_DATASETS_DIR/carmen (Intel, ACES, Freiburg 101).
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>
#include <ostream>

#include "tests/tools/cli_map_json.h"
#include "tests/tools/cli_run.h"

namespace dsloc {
namespace {

using testing_cli::JsonNumber;
using testing_cli::RunCli;
namespace fs = std::filesystem;

struct LogCase {
  const char* name;
  // Regression bounds: measured at 384c28e x 1.5 (ATE) and x 0.5 (F1). Registration does NOT
  // beat the raw odometry of these logs yet (odometry-only ATE mean 0.088 / 0.537 / 1.316 m,
  // F1 0.537 / 0.146 / 0.126 for Freiburg / ACES / Intel); see the issue 5 report.
  double max_ate_mean;  // m, registered trajectory vs reference poses
  double min_f1;        // registered map vs reference-pose map, within one cell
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
  std::cerr << c.name << " build: " << r2.out << c.name << " compare: " << cmp.out;
  EXPECT_LT(JsonNumber(r2.out, "ate_mean_m"), c.max_ate_mean);
  EXPECT_GT(JsonNumber(cmp.out, "f1"), c.min_f1);
  EXPECT_GT(JsonNumber(r2.out, "registered"), 0.1 * JsonNumber(r2.out, "scans"));
}

// Measured ATE mean / F1: Freiburg 0.919 m / 0.083, ACES 4.164 m / 0.113, Intel 3.234 m / 0.084.
INSTANTIATE_TEST_SUITE_P(Carmen, RealLog,
                         testing::Values(LogCase{"freiburg-101", 1.4, 0.04},
                                         LogCase{"aces", 6.3, 0.06}, LogCase{"intel", 4.9, 0.04}),
                         [](const auto& info) {
                           std::string n = info.param.name;
                           for (char& ch : n) ch = ch == '-' ? '_' : ch;
                           return n;
                         });

}  // namespace
}  // namespace dsloc
