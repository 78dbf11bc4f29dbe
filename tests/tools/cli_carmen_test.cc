// CLI tests of the CARMEN reader's report and flags on `dsloc map build` and `dsloc replay`:
// the report on stderr and as the "log" object of --json, --fov, --max-range,
// --clip-to-max-range and --laser-offset, and replay's localization file keys.
// Source: tools/cli_carmen.h; core/io/carmen_report.h; scenarios/run_scenario.h.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/support/cli_run.h"
#include "tests/tools/cli_map_json.h"

namespace dsloc {
namespace {

using testing_cli::JsonNumber;
using testing_cli::RunCli;
namespace fs = std::filesystem;

std::string Tmp(const std::string& name) { return (fs::path(testing::TempDir()) / name).string(); }

// A log of `params`, then eight scans of `beams` beams (readings `reading`, one of 12 m) in a
// square room while the robot drives 0.1 m per scan, each after its odometry, with NEFF lines.
std::string WriteLog(const std::string& name, const std::string& params, int beams,
                     const std::string& reading = "3.0") {
  std::string text = params;
  for (int k = 0; k < 8; ++k) {
    const std::string x = std::to_string(0.1 * k), t = std::to_string(k + 1);
    text += "ODOM " + x + " 0 0 0 0 0 " + t + " h " + t + "\nFLASER " + std::to_string(beams);
    for (int i = 0; i < beams; ++i) text += i == beams / 2 ? " 12.0" : " " + reading;
    text += " " + x + " 0 0 " + x + " 0 0 " + t + " h " + t + "\nNEFF 30\n";
  }
  const std::string path = Tmp(name);
  std::ofstream(path) << text;
  return path;
}

std::string Between(const std::string& s, const std::string& from) {
  const std::size_t at = s.find(from);
  return at == std::string::npos ? "" : s.substr(at);
}

const std::string kRes = "PARAM laser_front_laser_resolution 0.5 nohost 0\n";

TEST(CliCarmen, BuildPrintsTheReportOnStderrAndAsAnObjectInJson) {
  const std::string log =
      WriteLog("report.log", kRes + "PARAM laser_front_laser_fov 3.14159 nohost 0\nFOO 1 2\n", 361);
  auto r = RunCli("map build " + log + " -o " + Tmp("report.yaml") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string j = Between(r.out, "\"log\":{");
  ASSERT_FALSE(j.empty()) << r.out;
  EXPECT_NE(j.find("\"NEFF\":{\"read\":0,\"skipped\":0,\"ignored\":8}"), std::string::npos) << j;
  EXPECT_NE(j.find("\"FOO\":{\"read\":0,\"skipped\":0,\"ignored\":1}"), std::string::npos) << j;
  EXPECT_NE(j.find("\"FLASER\":{\"read\":8"), std::string::npos) << j;
  EXPECT_NE(j.find("\"name\":\"laser_front_laser_fov\",\"value\":\"3.14159\",\"line\":2"),
            std::string::npos)
      << j;
  EXPECT_NEAR(JsonNumber(j, "fov_deg"), 180.0, 1e-3);
  EXPECT_NE(j.find("read as radians"), std::string::npos) << j;
  EXPECT_NE(r.err.find("warning: PARAM laser_front_laser_fov 3.14159 (line 2) read as radians"),
            std::string::npos)
      << r.err;
  r = RunCli("map build " + log + " -o " + Tmp("report.yaml"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("    NEFF: 0 read, 0 skipped, 8 ignored"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("  timestamps: timestamps used"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("NEFF"), std::string::npos) << "the report goes to stderr";
}

TEST(CliCarmen, FovFlagDecidesAContradictionThatIsOtherwiseRefused) {
  const std::string log =
      WriteLog("fov.log", kRes + "PARAM laser_front_laser_fov 90 nohost 0\n", 361);
  auto r = RunCli("map build " + log + " -o " + Tmp("fov.yaml"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("fov.log:2: PARAM laser_front_laser_fov 90 disagrees"), std::string::npos)
      << r.err;
  r = RunCli("map build " + log + " -o " + Tmp("fov.yaml") + " --fov 180 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NEAR(JsonNumber(r.out, "fov_deg"), 180.0, 1e-9);
  EXPECT_NE(r.out.find("\"from\":\"PARAM laser_front_laser_fov 90 (line 2)\",\"to\":\"180 deg "
                       "(--fov)\""),
            std::string::npos)
      << r.out;
  r = RunCli("replay " + log + " --map " + Tmp("fov.yaml") + " --fov 180 --quiet --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NEAR(JsonNumber(r.out, "fov_deg"), 180.0, 1e-9);
}

TEST(CliCarmen, MaxRangeParamBelowReadingsKeepsThemUnlessClippedOrOverridden) {
  const std::string log = WriteLog("range.log", "PARAM robot_front_laser_max 10 nohost 0\n", 181);
  const std::string out = " -o " + Tmp("range.yaml") + " --json";
  auto r = RunCli("map build " + log + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(JsonNumber(r.out, "range_max_m"), 12.0);
  EXPECT_EQ(JsonNumber(r.out, "readings_above_param"), 8);
  EXPECT_NE(r.err.find("readings kept, maximum range raised to the largest reading 12 m"),
            std::string::npos)
      << r.err;
  r = RunCli("map build " + log + out + " --clip-to-max-range");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(JsonNumber(r.out, "range_max_m"), 10.0);
  EXPECT_EQ(JsonNumber(r.out, "no_return"), 8);
  r = RunCli("map build " + log + out + " --max-range 5");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(JsonNumber(r.out, "range_max_m"), 5.0);
  EXPECT_EQ(JsonNumber(r.out, "no_return"), 8);
  EXPECT_EQ(JsonNumber(r.out, "readings_above_param"), 8);
  r = RunCli("replay " + log + " --map " + Tmp("range.yaml") + " --max-range 11 --quiet --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(JsonNumber(r.out, "range_max_m"), 11.0);
}

TEST(CliCarmen, LaserOffsetFlagIsAppliedAndReported) {
  const std::string log =
      WriteLog("offset.log", "PARAM robot_frontlaser_offset -0.04 nohost 0\n", 181);
  auto r = RunCli("map build " + log + " -o " + Tmp("offset.yaml") + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"laser_offset\":\"PARAM robot_frontlaser_offset -0.04 (line 1) "
                       "recorded, none applied"),
            std::string::npos)
      << r.out;
  r = RunCli("map build " + log + " -o " + Tmp("offset.yaml") +
             " --json --laser-offset 0.2 "
             "--poses reference");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"laser_offset\":\"--laser-offset 0.2 m applied"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("\"to\":\"0.2 m (--laser-offset)\""), std::string::npos) << r.out;
  r = RunCli("replay " + log + " --map " + Tmp("offset.yaml") +
             " --laser-offset 0.2 --quiet --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("--laser-offset 0.2 m applied"), std::string::npos) << r.out;
}

// The error of the first timeline line ("t 0.00 s  scan 0  {...}  error 0.69 m").
double FirstError(const std::string& out) {
  const std::size_t at = out.find("error ");
  return at == std::string::npos ? -1.0 : std::stod(out.substr(at + 6));
}

TEST(CliCarmen, ReplayHonoursInitialPoseKnownAndAcceptsFeatureMap) {
  const std::string log = WriteLog("known.log", "", 181);
  const std::string map = Tmp("known.yaml");
  ASSERT_EQ(RunCli("map build " + log + " --poses reference -o " + map).exit_code, 0);
  const std::string known = Tmp("known_loc.yaml"), unknown = Tmp("unknown_loc.yaml");
  std::ofstream(known) << "initial_pose: known\nfeature_map: true\n";
  std::ofstream(unknown) << "initial_pose: unknown\n";
  const auto k =
      RunCli("replay " + log + " --map " + map + " --localization " + known + " --quiet");
  const auto u =
      RunCli("replay " + log + " --map " + map + " --localization " + unknown + " --quiet");
  ASSERT_EQ(k.exit_code, 0) << k.err;
  ASSERT_EQ(u.exit_code, 0) << u.err;
  // Known: the samples start around the first reference pose (sd 0.15 m), so the best sample
  // at the first scan is on it; unknown: uniform over the room, seed 1 puts it 0.69 m away.
  EXPECT_LT(FirstError(k.out), 0.1) << k.out;
  EXPECT_GT(FirstError(u.out), 0.3) << u.out;
}

}  // namespace
}  // namespace dsloc
