// FfmpegEncoder: every frame written comes back decoded at its size and nearly its colour, for
// each encoder and preset dsloc names; wrong frames and unknown encoders are errors.
// Source: sim/render/ffmpeg_encoder.h.
#include "sim/render/ffmpeg_encoder.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <opencv2/videoio.hpp>
#include <stdexcept>
#include <string>

namespace dsloc {
namespace {

std::string Temp(const std::string& name) { return ::testing::TempDir() + name; }

// A frame of one colour that changes with k, so each decoded frame can be told apart.
cv::Mat Frame(int k) { return cv::Mat(96, 160, CV_8UC3, cv::Scalar(20 * k, 200 - 10 * k, 90)); }

TEST(FfmpegEncoder, EveryFrameDecodesAtItsSizeAndColour) {
  struct Run {
    const char* file;
    const char* encoder;
    const char* preset;
  };
  for (const Run r : {Run{"enc_ultrafast.mp4", "libx264", "ultrafast"},
                      Run{"enc_veryfast.mkv", "libx264", "veryfast"},
                      Run{"enc_mpeg4.mp4", "mpeg4", ""}, Run{"enc_mjpeg.avi", "mjpeg", ""}}) {
    const std::string path = Temp(r.file);
    {
      FfmpegEncoder enc({path, r.encoder, 10.0, 160, 96, r.preset, 0});
      for (int k = 0; k < 8; ++k) enc.Write(Frame(k));
      enc.Finish();
    }
    cv::VideoCapture in(path, cv::CAP_FFMPEG);
    ASSERT_TRUE(in.isOpened()) << r.file;
    cv::Mat f;
    int k = 0;
    while (in.read(f)) {
      ASSERT_EQ(f.size(), cv::Size(160, 96)) << r.file;
      const cv::Scalar mean = cv::mean(f), want = cv::mean(Frame(k));
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(mean[c], want[c], 6.0) << r.file << " frame " << k;
      ++k;
    }
    EXPECT_EQ(k, 8) << r.file;
    EXPECT_NEAR(in.get(cv::CAP_PROP_FPS), 10.0, 1e-6) << r.file;
    std::filesystem::remove(path);
  }
}

TEST(FfmpegEncoder, WrongFramesAndUnknownEncodersAreErrors) {
  const std::string path = Temp("enc_errors.mp4");
  {
    FfmpegEncoder enc({path, "libx264", 10.0, 160, 96, "ultrafast", 1});
    EXPECT_THROW(enc.Write(cv::Mat(96, 161, CV_8UC3)), std::invalid_argument);
    EXPECT_THROW(enc.Write(cv::Mat(96, 160, CV_8UC4)), std::invalid_argument);
    enc.Write(Frame(0));
    enc.Finish();
    EXPECT_THROW(enc.Write(Frame(1)), std::logic_error);
  }
  EXPECT_THROW(FfmpegEncoder({path, "no_such_encoder", 10.0, 160, 96, "", 0}), std::runtime_error);
  EXPECT_THROW(FfmpegEncoder({path, "libx264", 10.0, 160, 96, "no_such_preset", 0}),
               std::runtime_error);
  EXPECT_THROW(FfmpegEncoder({"/nonexistent-dir/a.mp4", "libx264", 10.0, 160, 96, "", 0}),
               std::runtime_error);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace dsloc
