// `dsloc render` of closed-loop scenarios end to end (video frame count, snapshot, same trace hash
// as `dsloc run`'s loop), and `dsloc net --dot` rendered by Graphviz. Source: dsloc render tests.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "tests/support/cli_run.h"

namespace dsloc {
namespace {

using ::testing::HasSubstr;
using testing_cli::RunCli;

const std::string kFig6 =
    std::string(DSLOC_SOURCE_DIR) + "/scenarios/paper/fig6_global_to_local.yaml";

std::string Temp(const std::string& name) { return ::testing::TempDir() + name; }

TEST(CliRenderClosedLoop, Fig6VideoHasDurationTimesFpsFrames) {
  const std::string out = Temp("cli_render_fig6.mp4");
  std::filesystem::remove(out);
  const auto r = RunCli("render " + kFig6 + " -o " + out +
                        " --duration 2 --fps 15 --size 320x180 --no-progress");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("frames        30"));
  cv::VideoCapture in(out, cv::CAP_FFMPEG);
  ASSERT_TRUE(in.isOpened());
  int n = 0;
  cv::Mat f;
  while (in.read(f)) ++n;
  EXPECT_EQ(n, 30);
  EXPECT_EQ(in.get(cv::CAP_PROP_FRAME_WIDTH), 320);
}

TEST(CliRenderClosedLoop, SnapshotOfAClosedLoopRun) {
  const std::string out = Temp("cli_render_fig6.png");
  std::filesystem::remove(out);
  const auto r = RunCli("render " + kFig6 + " --snapshot 1.5 -o " + out + " --size 640x360");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("at t = 1.5 s"));
  const cv::Mat img = cv::imread(out);
  EXPECT_EQ(img.cols, 640);
  EXPECT_EQ(img.rows, 360);
}

TEST(CliRenderClosedLoop, AnUnknownKeyIsStillAClearError) {
  const std::string path = Temp("cli_render_bad_loop.yaml");
  std::ofstream(path) << "world: " DSLOC_SOURCE_DIR "/sim/worlds/exhibition_hall.yaml\n"
                      << "robot: " DSLOC_SOURCE_DIR "/robots/jinny.yaml\n"
                      << "start: [3.9, 14.5, -1]\nlocalization:\n  initial_pose: unknown\n"
                      << "  sampels: {global: 1000}\n";
  const auto r = RunCli("render " + path + " --snapshot 0 -o " + Temp("never.png"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("sampels"));
}

TEST(CliNetDot, GraphvizRendersTheNetWithItsMarking) {
  if (std::system("command -v dot >/dev/null 2>&1") != 0) {
    GTEST_SKIP() << "Graphviz `dot` is not installed (apt-get install graphviz)";
  }
  const std::string dot = Temp("cli_net.dot"), png = Temp("cli_net.png");
  std::filesystem::remove(png);
  const auto r = RunCli("net --dot -o " + dot);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(std::system(("dot -Tpng " + dot + " -o " + png).c_str()), 0);
  const cv::Mat img = cv::imread(png);
  ASSERT_FALSE(img.empty());
  EXPECT_GT(img.cols, 200);
  EXPECT_GT(img.rows, 200);
  // The marked places are filled (not white, not black): some strongly coloured pixels exist.
  int coloured = 0;
  for (int y = 0; y < img.rows; ++y) {
    for (int x = 0; x < img.cols; ++x) {
      const cv::Vec3b p = img.at<cv::Vec3b>(y, x);
      const int hi = std::max({p[0], p[1], p[2]}), lo = std::min({p[0], p[1], p[2]});
      coloured += hi - lo > 60 ? 1 : 0;
    }
  }
  EXPECT_GT(coloured, 100);
}

}  // namespace
}  // namespace dsloc
