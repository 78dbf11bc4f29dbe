// A video encoder writing BGR frames into a container file through FFmpeg's libavcodec and
// libavformat (libx264 for H.264, with its speed preset and thread count chosen by the caller).
// Source: FFmpeg's encode/mux API (avcodec_send_frame, avcodec_receive_packet,
// av_interleaved_write_frame).
#pragma once

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <string>

namespace dsloc {

struct EncoderSpec {
  std::string path;           // the container is chosen from its extension
  std::string encoder;        // FFmpeg encoder name: libx264, mpeg4 or mjpeg
  double fps = 30.0;          // finite, > 0
  int width = 0, height = 0;  // even, > 0
  std::string preset;         // libx264 only: ultrafast ... veryslow (empty: x264's default)
  int threads = 0;            // encoder threads, 0: the encoder chooses
};

class FfmpegEncoder {
 public:
  // Opens the encoder and the file; throws std::runtime_error (with FFmpeg's reason) when the
  // encoder is missing or does not open, or the file cannot be created.
  explicit FfmpegEncoder(const EncoderSpec& spec);
  ~FfmpegEncoder();  // releases everything; the file is left as far as written
  FfmpegEncoder(const FfmpegEncoder&) = delete;
  FfmpegEncoder& operator=(const FfmpegEncoder&) = delete;

  void Write(const cv::Mat& bgr);  // CV_8UC3 of the spec's size, else std::invalid_argument
  // Drains the encoder and writes the container's trailer; Write may not follow.
  void Finish();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dsloc
