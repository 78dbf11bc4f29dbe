// Overlapped frame production: render on the caller's thread, overlay and sink on a worker.
// Source: sim/render/README.md (overlap rendering, readback, encoding).
#include "sim/render/frame_pipeline.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>
#include <utility>

namespace dsloc {

FramePipeline::FramePipeline(FrameRenderer& renderer, FrameSink sink, int depth)
    : renderer_(renderer), sink_(std::move(sink)) {
  const int n = std::max(1, depth);
  for (int i = 0; i < n; ++i) {
    buffers_.emplace_back(renderer.height(), renderer.width(), CV_8UC3);
    free_.push_back(i);
  }
  worker_ = std::thread([this] { Work(); });
}

FramePipeline::~FramePipeline() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    closing_ = true;
  }
  changed_.notify_all();
  if (worker_.joinable()) worker_.join();
}

void FramePipeline::RethrowIfFailed() {
  if (error_) std::rethrow_exception(error_);
}

void FramePipeline::Submit(const FrameContent& content) {
  int buffer = -1;
  {
    std::unique_lock<std::mutex> lock(mu_);
    changed_.wait(lock, [this] { return !free_.empty() || error_; });
    RethrowIfFailed();
    buffer = free_.front();
    free_.pop_front();
  }
  // The buffer is ours alone until the worker gives it back.
  cv::Mat& frame = buffers_[static_cast<std::size_t>(buffer)];
  renderer_.RenderScene(content, bgra_);
  cv::cvtColor(bgra_, frame, cv::COLOR_BGRA2BGR);
  renderer_.overlay().Paint(content, frame);
  {
    std::lock_guard<std::mutex> lock(mu_);
    jobs_.push_back({next_index_++, buffer});
  }
  changed_.notify_all();
}

void FramePipeline::Finish() {
  std::unique_lock<std::mutex> lock(mu_);
  changed_.wait(lock,
                [this] { return error_ || (jobs_.empty() && free_.size() == buffers_.size()); });
  RethrowIfFailed();
}

void FramePipeline::Work() {
  for (;;) {
    Job job;
    {
      std::unique_lock<std::mutex> lock(mu_);
      changed_.wait(lock, [this] { return closing_ || !jobs_.empty(); });
      if (jobs_.empty()) return;  // closing and drained
      job = std::move(jobs_.front());
      jobs_.pop_front();
    }
    bool failed = false;
    {
      std::lock_guard<std::mutex> lock(mu_);
      failed = static_cast<bool>(error_);
    }
    if (!failed) {
      try {
        sink_(job.index, buffers_[static_cast<std::size_t>(job.buffer)]);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu_);
        if (!error_) error_ = std::current_exception();
      }
    }
    {
      std::lock_guard<std::mutex> lock(mu_);
      free_.push_back(job.buffer);
    }
    changed_.notify_all();
  }
}

}  // namespace dsloc
