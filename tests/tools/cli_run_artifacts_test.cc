// `dsloc run --artifacts DIR` with `--junit`: a deliberately failing scenario (built here) gives a
// JUnit <failure> naming the expectation, expected and actual value, and DIR holds its trace, an
// H.264 clip and a README.txt with the command; a passing run writes nothing; --seeds keeps one
// folder per failing seed; an unwritable DIR is bad input.
// Source: README.md (`dsloc run --artifacts`); docs/ci.md.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/videoio.hpp>
#include <pugixml.hpp>
#include <sstream>

#include "tests/support/cli_run.h"
#include "tests/support/input_files.h"

namespace dsloc {
namespace {

using ::testing::HasSubstr;
using testing_cli::RunCli;
namespace fs = std::filesystem;

// Two checks that cannot pass: P2 is marked from the first update on (no feature map), and no
// final error is below 1 nm.
std::string Failing(const std::string& name) {
  return testing_files::OfficeScenario(
      name, 2, "expect:\n  never: [P2]\n  pose_error: {final_below: 1e-9}\n");
}

std::string Fresh(const std::string& name) {
  const std::string dir = ::testing::TempDir() + name;
  fs::remove_all(dir);
  return dir;
}

std::string Read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(CliRunArtifacts, AFailingRunGivesAJUnitFailureAndItsFolder) {
  const std::string scenario = Failing("artifacts_failing.yaml");
  const std::string dir = Fresh("cli_artifacts_failing");
  const std::string junit = ::testing::TempDir() + "cli_artifacts_failing.xml";
  const auto r = RunCli("run " + scenario + " --seed 2 --junit " + junit + " --artifacts " + dir);
  ASSERT_EQ(r.exit_code, 1) << r.out << r.err;

  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_file(junit.c_str()));
  const pugi::xml_node suite = doc.document_element().child("testsuite");
  EXPECT_EQ(suite.attribute("failures").as_int(), 2);
  std::vector<std::string> messages;
  for (const pugi::xml_node tc : suite.children("testcase")) {
    if (tc.child("failure")) messages.push_back(tc.child("failure").attribute("message").value());
  }
  ASSERT_EQ(messages.size(), 2u);
  EXPECT_THAT(messages[0], HasSubstr("never [P2]: P2 at "));
  EXPECT_THAT(messages[1],
              ::testing::ContainsRegex("^final position error < 0.00 m: was [0-9]+\\.[0-9]+ m$"));

  const fs::path folder = fs::path(dir) / "artifacts_failing_seed2";
  EXPECT_THAT(r.out, HasSubstr("artifacts " + folder.string() + ":"));
  std::istringstream trace(Read(folder / "trace.jsonl"));
  int rows = 0;
  for (std::string line; std::getline(trace, line);) rows += line.rfind("{\"tick\":", 0) == 0;
  EXPECT_GT(rows, 5);
  cv::VideoCapture clip((folder / "clip.mp4").string(), cv::CAP_FFMPEG);
  ASSERT_TRUE(clip.isOpened());
  EXPECT_EQ(static_cast<int>(clip.get(cv::CAP_PROP_FOURCC)),
            cv::VideoWriter::fourcc('a', 'v', 'c', '1'));
  EXPECT_EQ(clip.get(cv::CAP_PROP_FRAME_WIDTH), 1280);
  EXPECT_EQ(clip.get(cv::CAP_PROP_FRAME_HEIGHT), 720);
  EXPECT_GE(clip.get(cv::CAP_PROP_FRAME_COUNT), 1);
  const std::string readme = Read(folder / "README.txt");
  // The folder's run is the failing run: the same trace hash as the report's.
  std::string hash;
  for (const pugi::xml_node p : suite.child("properties").children("property")) {
    if (std::string(p.attribute("name").value()) == "trace_hash")
      hash = p.attribute("value").value();
  }
  ASSERT_EQ(hash.size(), 16u);
  EXPECT_THAT(readme, HasSubstr("trace hash: " + hash + "\n"));
  EXPECT_THAT(readme, HasSubstr("dsloc run " + scenario + " --seed 2\n"));
  EXPECT_THAT(readme, HasSubstr("FAIL never [P2]: P2 at "));
  EXPECT_THAT(readme, HasSubstr("FAIL final position error < 0.00 m: was "));
  EXPECT_THAT(readme, HasSubstr("before the first failed check (never [P2]"));
}

TEST(CliRunArtifacts, APassingRunWritesNothing) {
  const std::string scenario = testing_files::OfficeScenario("artifacts_passing.yaml", 2, "");
  const std::string dir = Fresh("cli_artifacts_passing");
  const auto r = RunCli("run " + scenario + " --artifacts " + dir);
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_TRUE(fs::is_empty(dir));
  EXPECT_THAT(r.out, ::testing::Not(HasSubstr("artifacts " + dir)));
}

TEST(CliRunArtifacts, SeedsKeepOneFolderPerFailingSeed) {
  const std::string scenario = Failing("artifacts_seeds.yaml");
  const std::string dir = Fresh("cli_artifacts_seeds");
  const auto r = RunCli("run " + scenario + " --seeds 1-2 --jobs 2 --artifacts " + dir);
  ASSERT_EQ(r.exit_code, 1) << r.out << r.err;
  for (const std::string seed : {"1", "2"}) {
    const fs::path folder = fs::path(dir) / ("artifacts_seeds_seed" + seed);
    EXPECT_TRUE(fs::exists(folder / "trace.jsonl")) << folder;
    EXPECT_TRUE(fs::exists(folder / "clip.mp4")) << folder;
    EXPECT_TRUE(fs::exists(folder / "run.mcap")) << folder;
    EXPECT_THAT(Read(folder / "README.txt"),
                HasSubstr("dsloc run " + scenario + " --seed " + seed + "\n"));
    EXPECT_THAT(r.out, HasSubstr("artifacts " + folder.string()));
  }
}

TEST(CliRunArtifacts, AnUnwritableFolderIsBadInput) {
  const std::string scenario = Failing("artifacts_unwritable.yaml");
  const auto r = RunCli("run " + scenario + " --artifacts /proc/dsloc-artifacts");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--artifacts /proc/dsloc-artifacts"));
  const auto d = RunCli("run " + scenario + " --check-determinism --artifacts x");
  EXPECT_EQ(d.exit_code, 2);
}

}  // namespace
}  // namespace dsloc
