// Renders FrameContent to BGR images: GL scene, then the OpenCV overlay.
// Source: sim/render/README.md.
#include "sim/render/frame_renderer.h"

#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>

#include "sim/render/scene_builder.h"
#include "sim/render/view_overlay.h"

namespace dsloc {
namespace {

int CheckedWidth(int width, int height) {
  const std::string problem = FrameSizeProblem(width, height);
  if (!problem.empty()) throw std::invalid_argument(problem);
  return width;
}

}  // namespace

std::string FrameSizeProblem(int width, int height) {
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (width < kMinFrameWidth || height < kMinFrameHeight) {
    return "frame size " + size + " is too small (at least " + std::to_string(kMinFrameWidth) +
           "x" + std::to_string(kMinFrameHeight) + ")";
  }
  if (width > kMaxFrameWidth || height > kMaxFrameHeight) {
    return "frame size " + size + " is too large (at most " + std::to_string(kMaxFrameWidth) + "x" +
           std::to_string(kMaxFrameHeight) + ")";
  }
  if (width % 2 != 0 || height % 2 != 0) {
    return "frame size " + size + " must have an even width and height (video encoders need it)";
  }
  return "";
}

FrameLayout LayoutFor(int width, int height, const WorldGeometry* world) {
  if (!world) return FrameLayout(width, height, {0.0, 0.0}, {1.0, 1.0});
  return FrameLayout(width, height, world->min, world->max);
}

FrameOverlay::FrameOverlay(int width, int height, std::vector<NetCategoryDraw> categories)
    : width_(width),
      height_(height),
      panel_(std::move(categories), LayoutFor(width, height, nullptr)) {}

void FrameOverlay::Paint(const FrameContent& content, cv::Mat& frame) {
  const FrameLayout layout = LayoutFor(width_, height_, content.world.get());
  PaintViewOverlay(layout, frame);
  panel_.Paint(content, frame);
}

FrameRenderer::FrameRenderer(int width, int height)
    : FrameRenderer(width, height, LocalizationNetCategories()) {}

FrameRenderer::FrameRenderer(int width, int height, std::vector<NetCategoryDraw> categories)
    : width_(CheckedWidth(width, height)),
      height_(height),
      categories_(std::move(categories)),
      canvas_(width, height),
      overlay_(width, height, categories_) {}

FrameLayout FrameRenderer::Layout(const FrameContent& content) const {
  return LayoutFor(width_, height_, content.world.get());
}

void FrameRenderer::RenderScene(const FrameContent& content, cv::Mat& bgra) {
  if (bgra.rows != height_ || bgra.cols != width_ || bgra.type() != CV_8UC4 ||
      !bgra.isContinuous()) {
    bgra = cv::Mat(height_, width_, CV_8UC4);
  }
  if (content.world != uploaded_) {
    canvas_.SetWorld(content.world ? BuildWorldBatch(*content.world) : VertexBatch{});
    uploaded_ = content.world;
  }
  const FrameLayout layout = Layout(content);
  canvas_.Draw(BuildScene(content, layout), layout, bgra.data);
}

cv::Mat FrameRenderer::Render(const FrameContent& content) {
  RenderScene(content, scratch_);
  cv::Mat frame;
  cv::cvtColor(scratch_, frame, cv::COLOR_BGRA2BGR);
  overlay_.Paint(content, frame);
  return frame;
}

}  // namespace dsloc
