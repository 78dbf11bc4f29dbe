// Pixel helpers for the render tests: colour comparison within a tolerance around a point.
// Source: dsloc render tests (pixels within tolerance, never golden hashes).
#pragma once

#include <cmath>
#include <cstdlib>
#include <opencv2/core.hpp>

#include "sim/render/frame_layout.h"
#include "sim/render/vertex_batch.h"

namespace dsloc::testing_render {

inline bool Matches(const cv::Vec3b& got, Rgba want, int tol) {
  return std::abs(got[2] - want.r) <= tol && std::abs(got[1] - want.g) <= tol &&
         std::abs(got[0] - want.b) <= tol;
}

// True when some pixel within `radius` pixels of p has colour `want` (+-tol per channel).
inline bool ColourNear(const cv::Mat& img, PixelPoint p, Rgba want, int radius = 0, int tol = 40) {
  const int cx = static_cast<int>(std::floor(p.x)), cy = static_cast<int>(std::floor(p.y));
  for (int y = cy - radius; y <= cy + radius; ++y) {
    for (int x = cx - radius; x <= cx + radius; ++x) {
      if (x < 0 || y < 0 || x >= img.cols || y >= img.rows) continue;
      if (Matches(img.at<cv::Vec3b>(y, x), want, tol)) return true;
    }
  }
  return false;
}

// `c` drawn with alpha a over `under`, as GL's SRC_ALPHA, ONE_MINUS_SRC_ALPHA blend gives it.
inline Rgba Blend(Rgba c, Rgba under) {
  const double a = c.a / 255.0;
  auto mix = [a](int top, int bottom) {
    return static_cast<std::uint8_t>(std::lround(a * top + (1.0 - a) * bottom));
  };
  return {mix(c.r, under.r), mix(c.g, under.g), mix(c.b, under.b), 255};
}

}  // namespace dsloc::testing_render
