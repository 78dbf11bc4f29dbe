// MoveMetadataToFront on MP4 files OpenCV wrote (moov last): moov ends up before mdat, every
// frame decodes exactly as before (the chunk offsets follow), a second call changes nothing;
// VideoFile's MP4 is fast start; a file that is not MP4 is an error, one without mdat is left.
// Source: ISO/IEC 14496-12 (box layout); sim/render/mp4_faststart.h.
#include "sim/render/mp4_faststart.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "sim/render/video_file.h"

namespace dsloc {
namespace {

std::string Temp(const std::string& name) { return ::testing::TempDir() + name; }

// The top-level box types in file order.
std::vector<std::string> TopLevel(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<std::string> out;
  const std::uint64_t size = std::filesystem::file_size(path);
  std::uint64_t at = 0;
  while (at + 8 <= size) {
    unsigned char h[16] = {};
    in.seekg(static_cast<std::streamoff>(at));
    in.read(reinterpret_cast<char*>(h), 16);
    std::uint64_t n = (std::uint64_t{h[0]} << 24) | (h[1] << 16) | (h[2] << 8) | h[3];
    if (n == 1) {
      n = 0;
      for (int i = 8; i < 16; ++i) n = (n << 8) | h[i];
    }
    out.emplace_back(reinterpret_cast<const char*>(h + 4), 4);
    if (n < 8) break;
    at += n;
  }
  return out;
}

int IndexOf(const std::vector<std::string>& v, const std::string& s) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (v[i] == s) return static_cast<int>(i);
  }
  return -1;
}

std::vector<cv::Mat> Decode(const std::string& path) {
  cv::VideoCapture in(path, cv::CAP_FFMPEG);
  std::vector<cv::Mat> out;
  cv::Mat f;
  while (in.read(f)) out.push_back(f.clone());
  return out;
}

// 40 frames of a moving disc, written by OpenCV directly (no fast start).
void WriteWithOpenCv(const std::string& path, const std::string& fourcc) {
  cv::VideoWriter w(path, cv::CAP_FFMPEG,
                    cv::VideoWriter::fourcc(fourcc[0], fourcc[1], fourcc[2], fourcc[3]), 20.0,
                    cv::Size(160, 96), true);
  ASSERT_TRUE(w.isOpened());
  for (int k = 0; k < 40; ++k) {
    cv::Mat m(96, 160, CV_8UC3, cv::Scalar(40, 80, 120));
    cv::circle(m, {4 * k, 48}, 12, {255, 255, 255}, -1);
    w.write(m);
  }
}

TEST(Mp4FastStart, MovesMoovBeforeMdatAndEveryFrameStaysTheSame) {
  for (const std::string codec : {"avc1", "mp4v"}) {
    const std::string path = Temp("faststart_" + codec + ".mp4");
    WriteWithOpenCv(path, codec);
    auto boxes = TopLevel(path);
    ASSERT_GT(IndexOf(boxes, "moov"), IndexOf(boxes, "mdat")) << codec << ": OpenCV wrote it last";
    const std::vector<cv::Mat> before = Decode(path);
    ASSERT_EQ(before.size(), 40u) << codec;
    const auto size = std::filesystem::file_size(path);

    EXPECT_EQ(MoveMetadataToFront(path), FastStartResult::kMoved) << codec;
    boxes = TopLevel(path);
    EXPECT_LT(IndexOf(boxes, "moov"), IndexOf(boxes, "mdat")) << codec;
    EXPECT_EQ(std::filesystem::file_size(path), size);
    const std::vector<cv::Mat> after = Decode(path);
    ASSERT_EQ(after.size(), before.size()) << codec;
    for (std::size_t k = 0; k < after.size(); ++k) {
      EXPECT_EQ(cv::norm(after[k], before[k], cv::NORM_INF), 0.0) << codec << " frame " << k;
    }
    EXPECT_EQ(MoveMetadataToFront(path), FastStartResult::kAlreadyFirst);
  }
}

TEST(Mp4FastStart, VideoFileWritesFastStartMp4) {
  const std::string path = Temp("faststart_video_file.mp4");
  {
    VideoFile video({path, "avc1", 10.0, 160, 96});
    for (int k = 0; k < 5; ++k) video.Write(cv::Mat(96, 160, CV_8UC3, cv::Scalar(10 * k, 0, 0)));
    video.Commit();
  }
  const auto boxes = TopLevel(path);
  ASSERT_GE(IndexOf(boxes, "mdat"), 0);
  EXPECT_LT(IndexOf(boxes, "moov"), IndexOf(boxes, "mdat"));
  EXPECT_EQ(Decode(path).size(), 5u);
}

TEST(Mp4FastStart, NotMp4IsAnErrorAndNoMediaDataIsLeftAlone) {
  const std::string junk = Temp("faststart_junk.mp4");
  std::ofstream(junk) << "this is not an mp4 file at all";
  EXPECT_THROW(MoveMetadataToFront(junk), std::runtime_error);
  // One ftyp box only (size 16).
  const std::string ftyp = Temp("faststart_ftyp.mp4");
  std::ofstream(ftyp, std::ios::binary) << std::string(
      "\0\0\0\x10"
      "ftypisom\0\0\0\0",
      16);
  EXPECT_EQ(MoveMetadataToFront(ftyp), FastStartResult::kNotApplicable);
  EXPECT_EQ(std::filesystem::file_size(ftyp), 16u);
  EXPECT_THROW(MoveMetadataToFront(Temp("faststart_missing.mp4")), std::runtime_error);
}

}  // namespace
}  // namespace dsloc
