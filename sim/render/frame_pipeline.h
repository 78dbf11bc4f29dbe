// Overlapped frame production: the caller's thread renders (GL scene, read-back, overlay) into a
// pool of frames, a worker thread hands them to a sink (encoder) in order via a bounded queue.
// Source: sim/render/README.md (frame_pipeline.h: overlap, read-back, encoding).
#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <opencv2/core.hpp>
#include <thread>
#include <vector>

#include "sim/render/frame_renderer.h"

namespace dsloc {

// Receives each finished frame (CV_8UC3 BGR, valid only during the call) on the worker thread,
// with its 0-based submission index, in order.
using FrameSink = std::function<void(std::int64_t index, const cv::Mat& bgr)>;

class FramePipeline {
 public:
  // `depth` frames may be in flight (rendered, not yet consumed); 1 makes it serial.
  FramePipeline(FrameRenderer& renderer, FrameSink sink, int depth = 3);
  ~FramePipeline();
  FramePipeline(const FramePipeline&) = delete;
  FramePipeline& operator=(const FramePipeline&) = delete;

  // Renders `content` now and queues the frame; blocks while `depth` frames are in flight.
  // Rethrows the sink's first exception, if any.
  void Submit(const FrameContent& content);
  // Waits until every submitted frame reached the sink; rethrows the sink's first exception.
  void Finish();
  std::int64_t submitted() const { return next_index_; }

 private:
  struct Job {
    std::int64_t index;
    int buffer;
  };
  void Work();
  void RethrowIfFailed();

  FrameRenderer& renderer_;
  FrameSink sink_;
  cv::Mat bgra_;                  // GL target, render thread only
  std::vector<cv::Mat> buffers_;  // finished BGR frames
  std::mutex mu_;
  std::condition_variable changed_;
  std::deque<int> free_;
  std::deque<Job> jobs_;
  bool closing_ = false;
  std::exception_ptr error_;
  std::int64_t next_index_ = 0;
  std::thread worker_;
};

}  // namespace dsloc
