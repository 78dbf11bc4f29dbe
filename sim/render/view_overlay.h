// Text and marks drawn over the world view after read-back: the scale bar and a colour legend.
// Source: sim/render/README.md (scale bar); OpenCV text drawing.
#pragma once

#include <opencv2/core.hpp>

#include "sim/render/frame_layout.h"

namespace dsloc {

// The scale bar length (m) for a view of `pixels_per_metre`: 1, 2 or 5 times a power of ten, near
// 120 pixels at 1280x720.
double ScaleBarMetres(double pixels_per_metre, double text_scale);

// Paints the scale bar (bottom left of the view) and the legend (top left) into `frame`.
void PaintViewOverlay(const FrameLayout& layout, cv::Mat& frame);

}  // namespace dsloc
