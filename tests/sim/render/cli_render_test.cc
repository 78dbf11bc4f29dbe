// `dsloc render` end to end: video, PNG frames and snapshot; bad input exits 2 with a clear
// message and leaves an existing output file untouched. Source: dsloc render tests.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "tests/support/cli_run.h"

namespace dsloc {
namespace {

using ::testing::HasSubstr;
using testing_cli::RunCli;

const std::string kHall = std::string(DSLOC_SOURCE_DIR) + "/scenarios/examples/hall_walk.yaml";

std::string Temp(const std::string& name) { return ::testing::TempDir() + name; }

int CountFrames(const std::string& path) {
  cv::VideoCapture in(path, cv::CAP_FFMPEG);
  int n = 0;
  cv::Mat f;
  while (in.isOpened() && in.read(f)) ++n;
  return n;
}

// The renderer opens OSMesa and FFmpeg only when it renders (sim/render/shared_library.h): the
// program itself needs neither, nor OpenCV's image codecs, so it starts without loading them.
TEST(CliRender, TheProgramDoesNotLinkTheRenderingLibraries) {
  const std::string list = Temp("dsloc_needed.txt");
  ASSERT_EQ(std::system(("readelf -d " + std::string(DSLOC_CLI) + " > " + list).c_str()), 0);
  std::ifstream in(list);
  const std::string needed((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_THAT(needed, HasSubstr("(NEEDED)"));
  for (const char* lib : {"libOSMesa", "libavcodec", "libavformat", "libswscale",
                          "libopencv_imgcodecs", "libopencv_videoio"}) {
    EXPECT_THAT(needed, ::testing::Not(HasSubstr(lib))) << lib;
  }
}

TEST(CliRender, WritesAnMp4WithOneFramePerFramePeriodOfSimulatedTime) {
  const std::string out = Temp("cli_render.mp4");
  std::filesystem::remove(out);
  const auto r =
      RunCli("render " + kHall + " -o " + out + " --duration 1.5 --fps 10 --size 320x180");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("frames        15"));
  EXPECT_THAT(r.out, HasSubstr("trace hash"));
  EXPECT_THAT(r.err, HasSubstr("100%"));  // the progress bar
  EXPECT_EQ(CountFrames(out), 15);
  cv::VideoCapture in(out, cv::CAP_FFMPEG);
  const auto fourcc = static_cast<int>(in.get(cv::CAP_PROP_FOURCC));
  EXPECT_EQ(fourcc, cv::VideoWriter::fourcc('a', 'v', 'c', '1'));  // H.264 by default
  EXPECT_THAT(r.out, HasSubstr("(avc1"));
  EXPECT_EQ(in.get(cv::CAP_PROP_FRAME_WIDTH), 320);
  EXPECT_EQ(in.get(cv::CAP_PROP_FRAME_HEIGHT), 180);
  // The same trace hash as `dsloc sim`.
  const auto sim = RunCli("sim " + kHall + " --duration 1.5");
  const auto hash_line = [](const std::string& text) {
    return text.substr(text.find("trace hash"), 30);
  };
  EXPECT_EQ(hash_line(r.out), hash_line(sim.out));
}

TEST(CliRender, WritesEveryNthFrameAsPng) {
  const std::string dir = Temp("cli_render_frames");
  std::filesystem::remove_all(dir);
  const auto r = RunCli("render " + kHall + " --frames-dir " + dir +
                        " --duration 1 --fps 10 --every 3 --size 320x180 --no-progress");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (int k : {0, 3, 6, 9}) {
    char name[32];
    std::snprintf(name, sizeof name, "/frame_%06d.png", k);
    const cv::Mat png = cv::imread(dir + name);
    EXPECT_EQ(png.cols, 320) << name;
    EXPECT_EQ(png.rows, 180) << name;
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/frame_000001.png"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/frame_000010.png"));
}

TEST(CliRender, SnapshotWritesOnePng) {
  const std::string out = Temp("cli_snapshot.png");
  std::filesystem::remove(out);
  const auto r = RunCli("render " + kHall + " --snapshot 2.5 -o " + out + " --size 640x360");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const cv::Mat png = cv::imread(out);
  EXPECT_EQ(png.cols, 640);
  EXPECT_EQ(png.rows, 360);
}

TEST(CliRender, BadInputExitsTwoAndKeepsTheOldFile) {
  const std::string out = Temp("cli_keep.mp4");
  { std::ofstream(out) << "old"; }
  const std::string base = "render " + kHall + " --duration 0.5 --no-progress ";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"-o " + out + " --size 0x0", "too small"},
      {"-o " + out + " --size 1281x720", "even"},
      {"-o " + out + " --size 1280x721", "even"},
      {"-o " + out + " --size big", "WIDTHxHEIGHT"},
      {"-o " + out + " --size 1280x", "WIDTHxHEIGHT"},
      {"-o " + out + " --codec vp99", "unknown codec"},
      {"-o " + Temp("cli_bad.webm"), "container"},
      {"-o " + out + " --fps 0", "fps"},
      {"-o " + out + " --fps nan", "fps"},
      {"-o " + out + " --every 0", "--every"},
      {"-o /nonexistent-dsloc-folder/run.mp4", "does not exist"},
      {"-o " + ::testing::TempDir(), "folder"},
      {"", "nothing to write"},
      {"--snapshot 0.2 -o " + out, "PNG"},
      {"--snapshot 99 -o " + Temp("x.png"), "within the run"},
  };
  for (const auto& [args, message] : cases) {
    const auto r = RunCli(base + args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.err;
    EXPECT_THAT(r.err, HasSubstr(message)) << args;
    std::ifstream in(out);
    std::string text;
    std::getline(in, text);
    EXPECT_EQ(text, "old") << args;
  }
}

}  // namespace
}  // namespace dsloc
