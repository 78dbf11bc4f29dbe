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

// A (log, seed) the bars are measured not to hold for, pinned: its test fails the day they hold
// (then it moves to the passing cases). Orebro has 18 odometry messages for 237 scans (1 m and
// up to 77 deg between two scans); on the Infinite Corridor's seed 5 the estimate slides 1.05 m
// along the featureless corridor for one scan.
struct ReplayCase {
  const char* log;
  int seed;
  bool known_failure;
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

// Columns: 3 source, 13 published_error_m, 14 published_angle_error_deg (ReplayCsv).
ReplayFigures Figures(const std::string& csv_path) {
  std::ifstream in(csv_path);
  std::string line;
  std::getline(in, line);  // header
  std::vector<std::vector<std::string>> rows;
  while (std::getline(in, line)) rows.push_back(Split(line));
  ReplayFigures f;
  f.scans = rows.size();
  std::size_t published_after = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const bool published = rows[i].at(3) == "localizer";
    if (published) {
      const double error = std::stod(rows[i].at(13)), angle = std::stod(rows[i].at(14));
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
  const auto r = RunCli("replay " + log.string() + " --map " + ref + " --localization " + params +
                        " --seed " + std::to_string(c.seed) + " --quiet --trajectory " + csv);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const ReplayFigures f = Figures(csv);
  ASSERT_GT(f.scans, 0u);
  const bool early = f.first_correct && *f.first_correct <= f.scans / 4;
  std::cerr << tag << ": first correct P16 at scan "
            << (f.first_correct ? std::to_string(*f.first_correct) : "never") << " of " << f.scans
            << ", " << 100.0 * f.share_after << " % published after it, worst published error "
            << f.worst_published_m << " m\n";
  const bool bars = early && f.share_after >= 0.8 && f.worst_published_m <= 1.0;
  if (c.known_failure) {
    EXPECT_FALSE(bars) << tag << " now meets the bars: move it to the passing cases";
    return;
  }
  EXPECT_TRUE(early);
  EXPECT_GE(f.share_after, 0.8);
  EXPECT_LE(f.worst_published_m, 1.0);
}

std::vector<ReplayCase> Cases() {
  std::vector<ReplayCase> out;
  for (const char* log : {"intel", "aces", "freiburg-101", "freiburg-079", "seattle", "belgioioso",
                          "orebro", "infinite-corridor"}) {
    for (int seed = 1; seed <= 5; ++seed) {
      const bool known =
          std::string(log) == "orebro" || (std::string(log) == "infinite-corridor" && seed == 5);
      out.push_back({log, seed, known});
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
