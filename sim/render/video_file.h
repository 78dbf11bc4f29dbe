// An MP4 (or MKV/AVI) file written through FFmpeg into a temporary name renamed on Commit, so a
// failed run never leaves a partial file in place of an existing one.
// Source: FFmpeg libavcodec/libavformat (sim/render/ffmpeg_encoder.h); sim/render/README.md.
#pragma once

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <string>

namespace dsloc {

struct VideoSpec {
  std::string path;  // .mp4, .m4v, .mov, .mkv or .avi
  // avc1: H.264 (yuv420p, plays in browsers; needs an H.264 encoder in FFmpeg, Debian 12's
  // libavcodec59 has libx264), mp4v: MPEG-4 Part 2 (not in browsers), mjpg: Motion JPEG.
  std::string codec = "avc1";
  double fps = 30.0;
  int width = 1280, height = 720;
  // H.264 only: x264's speed preset (ultrafast ... placebo; slower presets compress better).
  // ultrafast writes Constrained Baseline, which every browser plays.
  std::string preset = "ultrafast";
  int threads = 0;  // encoder threads in [0, kMaxEncoderThreads]; 0: the encoder chooses
};

constexpr int kMaxEncoderThreads = 64;

// Empty when `spec` names a known container, codec and preset, a positive finite fps, a thread
// count in range and a valid size; else the reason (checked before any simulation work).
std::string VideoSpecProblem(const VideoSpec& spec);

// What a codec name writes, for messages: "H.264" (avc1), "MPEG-4 Part 2" (mp4v), "Motion JPEG"
// (mjpg); "unknown" otherwise.
std::string CodecDescription(const std::string& codec);

class VideoFile {
 public:
  // Opens the temporary file; throws InputError when the spec is bad or the encoder cannot open
  // (for avc1: the message says FFmpeg has no H.264 encoder and names --codec mp4v; no silent
  // fallback to another codec).
  explicit VideoFile(const VideoSpec& spec);
  ~VideoFile();  // removes the temporary file unless committed
  VideoFile(const VideoFile&) = delete;
  VideoFile& operator=(const VideoFile&) = delete;

  void Write(const cv::Mat& bgr);  // CV_8UC3, the spec's size
  // Closes the encoder, moves an MP4's metadata before its media data (fast start,
  // sim/render/mp4_faststart.h) and renames the temporary file onto the target path.
  void Commit();
  std::int64_t frames() const { return frames_; }
  const std::string& temporary_path() const { return temp_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  VideoSpec spec_;
  std::string temp_;
  std::string target_;  // spec_.path with symlinks resolved
  std::int64_t frames_ = 0;
  bool committed_ = false;
};

}  // namespace dsloc
