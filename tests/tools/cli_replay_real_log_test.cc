// Real-data bars of `dsloc replay` on the eight CARMEN logs with the shipped settings
// (scenarios/replay/carmen_logs.yaml, unknown start), seeds 1-5, from the --trajectory CSV.
// Source: logs in DSLOC_DATASETS_DIR/carmen; core/MAPPING.md "Replay".
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "tests/support/cli_run.h"

namespace dsloc {
namespace {

using testing_cli::RunCli;
namespace fs = std::filesystem;

// One log and seed; every case is asserted on all the bars.
struct ReplayCase {
  const char* log;
  int seed;
};

void PrintTo(const ReplayCase& c, std::ostream* os) { *os << c.log << "/" << c.seed; }

// What the bars read from one run's CSV rows.
struct ReplayFigures {
  std::size_t scans = 0;
  std::optional<std::size_t> first_correct;  // first published scan < 0.5 m and < 10 deg off
  double share_after = 0.0;                  // scans published from the first correct one on
  double worst_published_m = 0.0;
};

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string f; std::getline(ss, f, ',');) out.push_back(f);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// The columns by their header names (ReplayCsv).
ReplayFigures Figures(const std::string& csv_path) {
  std::ifstream in(csv_path);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = Split(line);
  const auto column = [&header](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << "no column " << name;
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t source = column("source"), error_m = column("published_error_m"),
                    angle_deg = column("published_angle_error_deg");
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) rows.push_back(Split(line));
  ReplayFigures f;
  f.scans = rows.size();
  std::size_t published_after = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const bool published = rows[i].at(source) == "localizer";
    if (published) {
      const double error = std::stod(rows[i].at(error_m));
      const double angle = std::stod(rows[i].at(angle_deg));
      f.worst_published_m = std::max(f.worst_published_m, error);
      if (!f.first_correct && error < 0.5 && angle < 10.0) f.first_correct = i;
    }
    if (f.first_correct && published) ++published_after;
  }
  if (f.first_correct) {
    f.share_after =
        static_cast<double>(published_after) / static_cast<double>(rows.size() - *f.first_correct);
  }
  return f;
}

class RealLogReplay : public testing::TestWithParam<ReplayCase> {};

// The bars: the first correct P16 within the first 25 % of the scans, at least 80 % of the scans
// from it on published (P16), no published pose more than 1 m from the reference.
TEST_P(RealLogReplay, LocalisesFromAnUnknownStart) {
  const ReplayCase c = GetParam();
  const fs::path log =
      fs::path(DSLOC_DATASETS_DIR) / "carmen" / (std::string(c.log) + "-corrected.log.gz");
  if (!fs::exists(log)) GTEST_SKIP() << "no CARMEN log " << log;
  const std::string dir = testing::TempDir();
  const std::string tag = std::string(c.log) + "_" + std::to_string(c.seed);
  const std::string ref = dir + tag + "_replay_ref.yaml", csv = dir + tag + "_replay.csv";
  const auto r1 = RunCli("map build " + log.string() + " -o " + ref + " --poses reference");
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  const std::string params = std::string(DSLOC_SOURCE_DIR) + "/scenarios/replay/carmen_logs.yaml";
  const auto r =
      RunCli("replay " + log.string() + " --map " + ref + " --localization " + params + " --seed " +
             std::to_string(c.seed) + " --quiet --json --trajectory " + csv);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Orebro's 18 ODOM messages for 237 scans: the motion comes from the scans; elsewhere from
  // the log's odometry.
  const std::string motion = std::string(c.log) == "orebro" ? "scans" : "odometry";
  EXPECT_NE(r.out.find("\"motion\":\"" + motion + "\""), std::string::npos) << r.out.substr(0, 80);
  const ReplayFigures f = Figures(csv);
  ASSERT_GT(f.scans, 0u);
  const bool early = f.first_correct.has_value() && *f.first_correct <= f.scans / 4;
  std::cerr << tag << ": first correct P16 at scan "
            << (f.first_correct ? std::to_string(*f.first_correct) : "never") << " of " << f.scans
            << ", " << 100.0 * f.share_after << " % published after it, worst published error "
            << f.worst_published_m << " m\n";
  EXPECT_TRUE(early) << "first correct publication not within the first 25 %";
  EXPECT_GE(f.share_after, 0.8) << "share of the scans published after the first correct one";
  EXPECT_LE(f.worst_published_m, 1.0) << "worst published error (m)";
}

std::vector<ReplayCase> Cases() {
  std::vector<ReplayCase> out;
  for (const char* log : {"intel", "aces", "freiburg-101", "freiburg-079", "seattle", "belgioioso",
                          "orebro", "infinite-corridor"}) {
    for (int seed = 1; seed <= 5; ++seed) {
      out.push_back({log, seed});
    }
  }
  return out;
}

INSTANTIATE_TEST_SUITE_P(Carmen, RealLogReplay, testing::ValuesIn(Cases()),
                         [](const auto& test_info) {
                           std::string n = std::string(test_info.param.log) + "_seed" +
                                           std::to_string(test_info.param.seed);
                           for (char& ch : n) ch = ch == '-' ? '_' : ch;
                           return n;
                         });

}  // namespace
}  // namespace dsloc
