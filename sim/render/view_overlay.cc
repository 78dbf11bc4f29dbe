// Text and marks drawn over the world view after read-back: the scale bar and a colour legend.
// Source: sim/render/README.md (scale bar); OpenCV text drawing.
#include "sim/render/view_overlay.h"

#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <string>

#include "sim/render/frame_style.h"

namespace dsloc {
namespace {

cv::Scalar Bgr(Rgba c) {
  return {static_cast<double>(c.b), static_cast<double>(c.g), static_cast<double>(c.r)};
}

}  // namespace

double ScaleBarMetres(double pixels_per_metre, double text_scale) {
  const double want = 120.0 * text_scale / pixels_per_metre;
  double best = 1.0, best_err = 1e300;
  for (int e = -3; e <= 4; ++e) {
    for (double m : {1.0, 2.0, 5.0}) {
      const double len = m * std::pow(10.0, e);
      const double err = std::abs(std::log(len / want));
      if (err < best_err) {
        best_err = err;
        best = len;
      }
    }
  }
  return best;
}

void PaintViewOverlay(const FrameLayout& layout, cv::Mat& frame) {
  const double s = layout.text_scale();
  auto px = [s](double v) { return static_cast<int>(std::lround(v * s)); };
  const int font = cv::FONT_HERSHEY_SIMPLEX;
  // Scale bar.
  const double metres = ScaleBarMetres(layout.pixels_per_metre(), s);
  const int len = static_cast<int>(std::lround(metres * layout.pixels_per_metre()));
  const int x0 = px(20), y0 = layout.height() - px(22);
  const cv::Scalar ink = Bgr(style::kScaleBar);
  cv::line(frame, {x0, y0}, {x0 + len, y0}, ink, std::max(1, px(3)));
  cv::line(frame, {x0, y0 - px(6)}, {x0, y0 + px(6)}, ink, std::max(1, px(2)));
  cv::line(frame, {x0 + len, y0 - px(6)}, {x0 + len, y0 + px(6)}, ink, std::max(1, px(2)));
  char label[32];
  std::snprintf(label, sizeof label, metres >= 1.0 ? "%.0f m" : "%.2g m", metres);
  cv::putText(frame, label, {x0, y0 - px(10)}, font, 0.5 * s, ink, 1, cv::LINE_AA);

  // Legend.
  struct Entry {
    const char* name;
    Rgba color;
  };
  static constexpr Entry kEntries[] = {
      {"robot / true pose", style::kTrue}, {"odometry", style::kOdometry},
      {"estimate", style::kEstimate},      {"particles", style::kParticle},
      {"beam hit", style::kBeamHit},       {"corrupted beam", style::kCorruptHit},
      {"pedestrian", style::kPerson},      {"path / goal", style::kGoal},
  };
  int y = px(22);
  for (const Entry& e : kEntries) {
    cv::rectangle(frame, {px(14), y - px(9), px(12), px(10)}, Bgr(e.color), cv::FILLED);
    cv::putText(frame, e.name, {px(32), y}, font, 0.42 * s, Bgr(style::kPanelText), 1, cv::LINE_AA);
    y += px(18);
  }
}

}  // namespace dsloc
