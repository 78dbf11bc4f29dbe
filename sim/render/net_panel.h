// The side panel: the seven Petri-net categories with the marked place highlighted (as in the
// paper's Fig. 3), the status measures against their thresholds, time and seed.
// Source: Lee & Chung (2006) Fig. 3 and Section IV; drawn with OpenCV text and shapes.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "sim/render/frame_content.h"
#include "sim/render/frame_layout.h"
#include "sim/render/net_categories.h"

namespace dsloc {

class NetPanel {
 public:
  // `categories` normally come from LocalizationNetCategories().
  NetPanel(std::vector<NetCategoryDraw> categories, const FrameLayout& layout);

  // Paints the panel into its column of `frame` (CV_8UC3, BGR). The part that only depends on
  // the marking and measures is cached; the time line is drawn every frame.
  void Paint(const FrameContent& content, cv::Mat& frame);

  // Centre (frame pixels) of the circle drawn for place `id`; for tests and layout checks.
  cv::Point PlaceCentre(const std::string& id) const;
  int place_radius() const { return radius_; }

 private:
  void PaintStatic(const FrameContent& content);
  int Px(double v) const;

  FrameLayout layout_;
  std::vector<NetCategoryDraw> rows_;
  int radius_;
  cv::Mat cache_;  // the panel column without the time line
  std::string cache_key_;
};

}  // namespace dsloc
