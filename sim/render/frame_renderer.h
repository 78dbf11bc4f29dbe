// Renders FrameContent to BGR images: the GL scene (OSMesa, llvmpipe) then the overlay (side
// panel, scale bar, legend) drawn with OpenCV on the read-back frame. Source: sim/render/README.md.
#pragma once

#include <memory>
#include <opencv2/core.hpp>

#include "sim/render/frame_content.h"
#include "sim/render/frame_layout.h"
#include "sim/render/net_panel.h"
#include "sim/render/osmesa_canvas.h"

namespace dsloc {

// Smallest frame the layout supports; sizes must be even (video encoders need 4:2:0 chroma).
inline constexpr int kMinFrameWidth = 160, kMinFrameHeight = 90;
inline constexpr int kMaxFrameWidth = 7680, kMaxFrameHeight = 4320;
// Empty when (width, height) is a valid frame size, else the reason.
std::string FrameSizeProblem(int width, int height);

// The layout for `world` (a unit square when null).
FrameLayout LayoutFor(int width, int height, const WorldGeometry* world);

// Panel, scale bar and legend; one per thread that paints (it caches the panel).
class FrameOverlay {
 public:
  FrameOverlay(int width, int height, std::vector<NetCategoryDraw> categories);
  void Paint(const FrameContent& content, cv::Mat& frame);
  const NetPanel& panel() const { return panel_; }

 private:
  int width_, height_;
  NetPanel panel_;
};

class FrameRenderer {
 public:
  // Throws std::invalid_argument for a bad size, std::runtime_error when OSMesa fails. The panel
  // shows `categories` (the localization net's when not given).
  FrameRenderer(int width, int height);
  FrameRenderer(int width, int height, std::vector<NetCategoryDraw> categories);

  int width() const { return width_; }
  int height() const { return height_; }
  FrameLayout Layout(const FrameContent& content) const;
  // The whole frame (scene and overlay) as a new image.
  cv::Mat Render(const FrameContent& content);
  // The GL scene only, into `bgra` (CV_8UC4, continuous, height x width; reallocated when it is
  // not), on this thread. Convert with cv::COLOR_BGRA2BGR before the overlay.
  void RenderScene(const FrameContent& content, cv::Mat& bgra);
  FrameOverlay& overlay() { return overlay_; }
  const std::vector<NetCategoryDraw>& categories() const { return categories_; }

 private:
  int width_, height_;
  std::vector<NetCategoryDraw> categories_;
  OsmesaCanvas canvas_;
  FrameOverlay overlay_;
  std::shared_ptr<const WorldGeometry> uploaded_;
  cv::Mat scratch_;  // BGRA target of Render()
};

}  // namespace dsloc
