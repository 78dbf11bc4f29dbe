// Where things go in a frame: the world view (left) with its world-to-pixel mapping and the side
// panel (right). Pixel rows grow downwards, world y upwards. Source: sim/render/README.md layout.
#pragma once

#include <algorithm>
#include <cmath>

#include "core/common/pose2.h"

namespace dsloc {

struct PixelPoint {
  double x = 0.0;  // column, 0 = left edge
  double y = 0.0;  // row, 0 = top edge
};

class FrameLayout {
 public:
  // A frame of width x height pixels showing the world box [min, max] (plus a margin).
  FrameLayout(int width, int height, Vec2 world_min, Vec2 world_max)
      : width_(width), height_(height) {
    panel_width_ = std::clamp(static_cast<int>(std::lround(width * 0.3125)), 1, width - 1);
    text_scale_ = std::min(height / 720.0, panel_width_ / 400.0);
    const double margin = std::max(4.0, 24.0 * std::min(1.0, height / 720.0));
    const double view_w = view_width() - 2.0 * margin, view_h = height - 2.0 * margin;
    const double world_w = std::max(world_max.x - world_min.x, 1e-3);
    const double world_h = std::max(world_max.y - world_min.y, 1e-3);
    scale_ = std::max(1e-6, std::min(view_w / world_w, view_h / world_h));
    // Centre the world in the view.
    const Vec2 centre = 0.5 * (world_min + world_max);
    left_ = centre.x - 0.5 * view_width() / scale_;
    top_ = centre.y + 0.5 * height / scale_;
  }

  int width() const { return width_; }
  int height() const { return height_; }
  int view_width() const { return width_ - panel_width_; }
  int panel_x() const { return view_width(); }
  int panel_width() const { return panel_width_; }
  double pixels_per_metre() const { return scale_; }
  // Font and line scale relative to a 1280x720 frame.
  double text_scale() const { return text_scale_; }

  // World box shown by the view (what the orthographic projection maps onto it).
  double world_left() const { return left_; }
  double world_right() const { return left_ + view_width() / scale_; }
  double world_top() const { return top_; }
  double world_bottom() const { return top_ - height_ / scale_; }

  PixelPoint ToPixel(Vec2 p) const { return {(p.x - left_) * scale_, (top_ - p.y) * scale_}; }
  Vec2 ToWorld(PixelPoint q) const { return {left_ + q.x / scale_, top_ - q.y / scale_}; }

 private:
  int width_, height_;
  int panel_width_;
  double text_scale_;
  double scale_;
  double left_, top_;
};

}  // namespace dsloc
