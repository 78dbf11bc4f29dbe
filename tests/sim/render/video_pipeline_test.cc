// MP4 output (H.264 and MPEG-4 Part 2): decodes with OpenCV to the expected codec, frame count and
// size; frames go through the
// pipeline in order and equal serial rendering; bad specs and failed runs leave no file behind.
// Source: dsloc render tests.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>
#include <vector>

#include "core/io/input_error.h"
#include "sim/render/frame_pipeline.h"
#include "sim/render/frame_renderer.h"
#include "sim/render/video_file.h"
#include "sim/render/world_geometry.h"
#include "tests/sim/test_worlds.h"

namespace dsloc {
namespace {

std::string Temp(const std::string& name) { return ::testing::TempDir() + name; }

class VideoPipelineTest : public ::testing::Test {
 protected:
  VideoPipelineTest() : physics_(testing_worlds::Room()) {
    world_ = std::make_shared<WorldGeometry>(ExtractWorldGeometry(physics_));
  }
  FrameContent At(int k) const {
    FrameContent c;
    c.world = world_;
    c.robot = RobotDraw{{1.0 + 0.1 * k, 5.0, 0.0}, 0.3, {}};
    c.time = k / 10.0;
    return c;
  }
  PhysicsWorld physics_;
  std::shared_ptr<const WorldGeometry> world_;
};

TEST_F(VideoPipelineTest, Mp4DecodesToTheFrameCountAndSize) {
  const std::string path = Temp("render_test.mp4");
  std::filesystem::remove(path);
  FrameRenderer r(320, 180);
  {
    VideoFile video({path, "mp4v", 10.0, 320, 180});
    FramePipeline pipeline(r, [&](std::int64_t, const cv::Mat& f) { video.Write(f); });
    for (int k = 0; k < 25; ++k) pipeline.Submit(At(k));
    pipeline.Finish();
    EXPECT_FALSE(std::filesystem::exists(path));  // still under its temporary name
    video.Commit();
    EXPECT_FALSE(std::filesystem::exists(video.temporary_path()));
  }
  cv::VideoCapture in(path, cv::CAP_FFMPEG);
  ASSERT_TRUE(in.isOpened());
  int frames = 0;
  cv::Mat f;
  while (in.read(f)) {
    EXPECT_EQ(f.cols, 320);
    EXPECT_EQ(f.rows, 180);
    ++frames;
  }
  EXPECT_EQ(frames, 25);
  EXPECT_NEAR(in.get(cv::CAP_PROP_FPS), 10.0, 1e-6);
}

std::string FourccText(double fourcc) {
  const auto v = static_cast<std::uint32_t>(fourcc);
  std::string s;
  for (int i = 0; i < 4; ++i) s += static_cast<char>((v >> (8 * i)) & 0xff);
  return s;
}

TEST_F(VideoPipelineTest, H264Mp4DecodesAsAvc1WithTheFrameCountAndSize) {
  const std::string path = Temp("render_test_h264.mp4");
  std::filesystem::remove(path);
  FrameRenderer r(320, 180);
  {
    VideoFile video({path, "avc1", 10.0, 320, 180});
    for (int k = 0; k < 25; ++k) video.Write(r.Render(At(k)));
    video.Commit();
  }
  cv::VideoCapture in(path, cv::CAP_FFMPEG);
  ASSERT_TRUE(in.isOpened());
  EXPECT_EQ(FourccText(in.get(cv::CAP_PROP_FOURCC)), "avc1");
  EXPECT_EQ(in.get(cv::CAP_PROP_FRAME_WIDTH), 320);
  EXPECT_EQ(in.get(cv::CAP_PROP_FRAME_HEIGHT), 180);
  EXPECT_EQ(in.get(cv::CAP_PROP_FRAME_COUNT), 25);
  int frames = 0;
  cv::Mat f;
  while (in.read(f)) {
    if (frames == 12) {
      // The decoded frame shows what was rendered (lossy: close, not equal).
      const cv::Mat want = r.Render(At(12));
      EXPECT_LT(cv::norm(f, want, cv::NORM_L1) / want.total() / 3, 8.0);
    }
    ++frames;
  }
  EXPECT_EQ(frames, 25);
  EXPECT_EQ(VideoSpec{}.codec, "avc1");  // the default
}

TEST_F(VideoPipelineTest, PipelineDeliversFramesInOrderEqualToSerialRendering) {
  FrameRenderer serial(320, 180);
  std::vector<cv::Mat> expected;
  for (int k = 0; k < 12; ++k) expected.push_back(serial.Render(At(k)));
  FrameRenderer r(320, 180);
  std::vector<std::int64_t> order;
  std::vector<cv::Mat> got;
  FramePipeline pipeline(
      r,
      [&](std::int64_t i, const cv::Mat& f) {
        order.push_back(i);
        got.push_back(f.clone());
      },
      3);
  for (int k = 0; k < 12; ++k) pipeline.Submit(At(k));
  pipeline.Finish();
  ASSERT_EQ(got.size(), expected.size());
  for (std::size_t k = 0; k < got.size(); ++k) {
    EXPECT_EQ(order[k], static_cast<std::int64_t>(k));
    EXPECT_EQ(cv::norm(got[k], expected[k], cv::NORM_INF), 0.0) << "frame " << k;
  }
}

TEST_F(VideoPipelineTest, SinkErrorsReachTheCaller) {
  FrameRenderer r(320, 180);
  FramePipeline pipeline(r, [](std::int64_t i, const cv::Mat&) {
    if (i == 2) throw std::runtime_error("disk full");
  });
  EXPECT_THROW(
      {
        for (int k = 0; k < 50; ++k) pipeline.Submit(At(k));
        pipeline.Finish();
      },
      std::runtime_error);
}

TEST_F(VideoPipelineTest, BadSpecsAreInputErrors) {
  EXPECT_NE(VideoSpecProblem({Temp("a.webm"), "mp4v", 30.0, 320, 180}), "");
  EXPECT_NE(VideoSpecProblem({Temp("a.mp4"), "xvid9", 30.0, 320, 180}), "");
  EXPECT_NE(VideoSpecProblem({Temp("a.mp4"), "mp4v", 0.0, 320, 180}), "");
  EXPECT_NE(VideoSpecProblem({Temp("a.mp4"), "mp4v", 30.0, 321, 180}), "");
  EXPECT_EQ(VideoSpecProblem({Temp("a.mp4"), "mp4v", 30.0, 320, 180}), "");
  EXPECT_NE(VideoSpecProblem({Temp("a.mp4"), "avc1", 30.0, 320, 180, "fastest"}), "");
  EXPECT_NE(VideoSpecProblem({Temp("a.mp4"), "avc1", 30.0, 320, 180, "medium", -1}), "");
  EXPECT_NE(VideoSpecProblem({Temp("a.mp4"), "avc1", 30.0, 320, 180, "medium", 65}), "");
  EXPECT_EQ(VideoSpecProblem({Temp("a.mp4"), "avc1", 30.0, 320, 180, "veryslow", 64}), "");
  EXPECT_THROW(VideoFile({"/nonexistent-dir/a.mp4", "mp4v", 30.0, 320, 180}), InputError);
  EXPECT_THROW(VideoFile({Temp("a.mp4"), "bogus", 30.0, 320, 180}), InputError);
}

TEST_F(VideoPipelineTest, AnAbandonedVideoLeavesTheOldFileInPlace) {
  const std::string path = Temp("render_keep.mp4");
  { std::ofstream(path) << "old contents"; }
  std::string temp;
  {
    VideoFile video({path, "mp4v", 10.0, 320, 180});
    FrameRenderer r(320, 180);
    video.Write(r.Render(At(0)));
    temp = video.temporary_path();
    EXPECT_TRUE(std::filesystem::exists(temp));
  }  // no Commit: as when the run fails
  EXPECT_FALSE(std::filesystem::exists(temp));
  std::ifstream in(path);
  std::string text;
  std::getline(in, text);
  EXPECT_EQ(text, "old contents");
}

}  // namespace
}  // namespace dsloc
