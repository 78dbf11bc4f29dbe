// The folder of a failed run: the trace (one JSON object per update), an H.264 clip of the window
// before the first failed check with the expected frame count, the run's MCAP, a README.txt with
// the command and the failed check, files added by the hook; a passing run writes nothing.
// FirstFailedCheck picks the earliest failure. Source: scenarios/artifacts/failure_artifacts.h.
#include "scenarios/artifacts/failure_artifacts.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>

#include "core/io/mcap/reader.h"
#include "tests/support/input_files.h"

namespace dsloc {
namespace {

using ::testing::HasSubstr;

std::string Read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

ArtifactRun Office(const std::string& name, const std::string& expect) {
  ArtifactRun run;
  run.scenario_path = testing_files::OfficeScenario(name, 2, expect);
  run.scenario = LoadRunScenario(run.scenario_path);
  run.seed = 5;
  run.command = "dsloc run " + run.scenario_path + " --seed 5";
  return run;
}

ArtifactOptions Small() {
  ArtifactOptions o;
  o.width = 320;
  o.height = 180;
  return o;
}

std::string Fresh(const std::string& name) {
  const std::string dir = ::testing::TempDir() + name;
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(FirstFailedCheck, TheEarliestFailureWinsAndEndOfRunChecksCountAtTheEnd) {
  std::vector<ExpectationResult> checks = {
      {"final position error < 0.10 m", false, "was 0.2 m", std::nullopt},
      {"never [P17]", false, "P17 at 4.00 s", 4.0},
      {"first P16 before 3.00 s", true, "at 1.00 s", std::nullopt},
      {"max position error < 0.50 m", false, "max 0.9 m", 4.0},
  };
  auto f = FirstFailedCheck(checks, 20.0);
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->index, 1u);  // 4.0 s, before the tie at 4.0 s and the end of the run
  EXPECT_EQ(f->time_s, 4.0);
  checks[1].pass = checks[3].pass = true;
  f = FirstFailedCheck(checks, 20.0);
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->index, 0u);
  EXPECT_EQ(f->time_s, 20.0);
  checks[0].pass = true;
  EXPECT_FALSE(FirstFailedCheck(checks, 20.0).has_value());
  // A window end past the run counts at the run's end.
  EXPECT_EQ(FirstFailedCheck({{"m", false, "", 99.0}}, 20.0)->time_s, 20.0);
}

TEST(FailureArtifacts, AFailedRunGetsTraceClipAndReadme) {
  // The final error can never be below 1 nm: judged at the end (2 s), the clip is its last 0.5 s.
  const ArtifactRun run =
      Office("artifacts_final.yaml", "expect:\n  pose_error: {final_below: 1e-9}\n");
  const std::string dir = Fresh("artifacts_final");
  ArtifactOptions o = Small();
  o.clip_seconds = 0.5;
  o.add_files = [](const std::filesystem::path& folder, const ArtifactRun& r) {
    std::ofstream(folder / "extra.txt") << r.seed;
  };
  const FailureArtifacts a = WriteFailureArtifacts(dir, run, o);
  ASSERT_TRUE(a.written);
  EXPECT_EQ(a.folder, dir + "/artifacts_final_seed5");
  EXPECT_EQ(a.files, (std::vector<std::string>{"README.txt", "clip.mp4", "extra.txt", "run.mcap",
                                               "trace.jsonl"}));
  EXPECT_THAT(a.first_failed, HasSubstr("final position error"));
  EXPECT_DOUBLE_EQ(a.clip_to_s, 2.0);
  EXPECT_DOUBLE_EQ(a.clip_from_s, 1.5);

  std::istringstream trace(Read(a.folder + "/trace.jsonl"));
  int rows = 0;
  for (std::string line; std::getline(trace, line); ++rows) {
    const auto j = nlohmann::json::parse(line);
    EXPECT_TRUE(j.contains("marking"));
  }
  EXPECT_GT(rows, 5);

  // The recording is of the same run: one status message per trace row.
  const mcap::McapContents mcap = mcap::ReadMcapFile(a.folder + "/run.mcap");
  std::uint16_t status = 0;
  for (const auto& [id, channel] : mcap.channels) {
    if (channel.topic == "/localizer/status") status = id;
  }
  ASSERT_NE(status, 0);
  EXPECT_EQ(std::count_if(mcap.messages.begin(), mcap.messages.end(),
                          [&](const mcap::Message& m) { return m.channel_id == status; }),
            rows);

  cv::VideoCapture clip(a.folder + "/clip.mp4", cv::CAP_FFMPEG);
  ASSERT_TRUE(clip.isOpened());
  EXPECT_EQ(static_cast<int>(clip.get(cv::CAP_PROP_FOURCC)),
            cv::VideoWriter::fourcc('a', 'v', 'c', '1'));
  EXPECT_EQ(clip.get(cv::CAP_PROP_FRAME_WIDTH), 320);
  EXPECT_EQ(clip.get(cv::CAP_PROP_FRAME_COUNT), 15);  // 0.5 s at 30 fps

  const std::string readme = Read(a.folder + "/README.txt");
  EXPECT_THAT(readme, HasSubstr(run.command));
  EXPECT_THAT(readme, HasSubstr("FAIL final position error < 0.00 m: was "));
  EXPECT_THAT(readme, HasSubstr("judged at the end of the run"));
  EXPECT_THAT(readme, HasSubstr("simulated time 1.50 - 2.00 s"));
  EXPECT_THAT(readme, HasSubstr("trace.jsonl  " + std::to_string(rows) + " rows"));
  EXPECT_THAT(readme, HasSubstr("extra.txt"));
  EXPECT_EQ(Read(a.folder + "/extra.txt"), "5");
  // Nothing left under a temporary name.
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    EXPECT_EQ(e.path().filename(), "artifacts_final_seed5");
  }
}

TEST(FailureArtifacts, TheClipEndsAtTheFirstFailure) {
  // P2 is marked from the first update on (no feature map): `never: [P2]` fails right away.
  const ArtifactRun run = Office("artifacts_never.yaml", "expect:\n  never: [P2]\n");
  const FailureArtifacts a = WriteFailureArtifacts(Fresh("artifacts_never"), run, Small());
  ASSERT_TRUE(a.written);
  EXPECT_THAT(a.first_failed, HasSubstr("never [P2]"));
  EXPECT_DOUBLE_EQ(a.clip_from_s, 0.0);
  EXPECT_LT(a.clip_to_s, 0.5);
  EXPECT_THAT(Read(a.folder + "/README.txt"), HasSubstr("(failed at "));
  cv::VideoCapture clip(a.folder + "/clip.mp4", cv::CAP_FFMPEG);
  EXPECT_GE(clip.get(cv::CAP_PROP_FRAME_COUNT), 1);
}

TEST(FailureArtifacts, APassingRunWritesNothing) {
  const ArtifactRun run = Office("artifacts_pass.yaml", "");
  const std::string dir = Fresh("artifacts_pass");
  const FailureArtifacts a = WriteFailureArtifacts(dir, run, Small());
  EXPECT_FALSE(a.written);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

}  // namespace
}  // namespace dsloc
