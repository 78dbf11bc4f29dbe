// The pre-registered feature map of line features (rho, theta, extent) that the ASF matches.
// Source: Lee & Chung (2006) Sec. II-B; OpenCV HoughLinesP for wall segments of the grid.
#include "core/features/feature_map.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace dsloc {

Vec2 LineFeature::Start() const {
  const Vec2 n{std::cos(theta), std::sin(theta)}, d{-n.y, n.x};
  return rho * n + t0 * d;
}
Vec2 LineFeature::End() const {
  const Vec2 n{std::cos(theta), std::sin(theta)}, d{-n.y, n.x};
  return rho * n + t1 * d;
}

LineFeature FeatureFromSegment(Vec2 a, Vec2 b) {
  const Vec2 dir = (1.0 / (b - a).Norm()) * (b - a);
  double theta = std::atan2(dir.x, -dir.y);  // normal (-dir.y, dir.x): dir rotated by +90 deg
  Vec2 n{std::cos(theta), std::sin(theta)};
  double rho = Dot(n, a);
  if (rho < 0.0) {
    rho = -rho;
    theta = NormalizeAngle(theta + std::numbers::pi);
    n = {std::cos(theta), std::sin(theta)};
  }
  const Vec2 d{-n.y, n.x};
  const double ta = Dot(d, a), tb = Dot(d, b);
  return {rho, theta, std::min(ta, tb), std::max(ta, tb)};
}

std::optional<ScanLine> ToSensorFrame(const LineFeature& f, const Pose2& sensor_pose,
                                      double max_range) {
  const Vec2 n{std::cos(f.theta), std::sin(f.theta)}, d{-n.y, n.x};
  const Vec2 t = sensor_pose.Translation();
  // Nearest point of the segment to the sensor.
  const double along = std::clamp(Dot(d, t), f.t0, f.t1);
  if ((f.rho * n + along * d - t).Norm() > max_range) return std::nullopt;
  double rho = f.rho - Dot(n, t);
  double theta = f.theta - sensor_pose.theta;
  if (rho < 0.0) {
    rho = -rho;
    theta += std::numbers::pi;
  }
  return ScanLine{rho, NormalizeAngle(theta), 0};
}

FeatureMap ExtractFeatureMap(const OccupancyGrid& grid, const FeatureExtractionParams& p) {
  cv::Mat occ(grid.height(), grid.width(), CV_8UC1, cv::Scalar(0));
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      if (grid.At({x, y}) == Cell::kOccupied) occ.at<std::uint8_t>(y, x) = 255;
    }
  }
  const double res = grid.resolution();
  const double min_cells = p.min_length / res;
  std::vector<cv::Vec4i> segs;
  cv::HoughLinesP(occ, segs, 1.0, std::numbers::pi / 180.0, static_cast<int>(min_cells * 0.5),
                  min_cells, std::max(1.0, p.max_gap / res));
  std::vector<LineFeature> raw;
  for (const cv::Vec4i& s : segs) {
    const Vec2 a = grid.CellCenter({s[0], s[1]}), b = grid.CellCenter({s[2], s[3]});
    if ((b - a).Norm() + res >= p.min_length) raw.push_back(FeatureFromSegment(a, b));
  }
  std::sort(raw.begin(), raw.end(),
            [](const LineFeature& a, const LineFeature& b) { return a.Length() > b.Length(); });
  FeatureMap out;
  for (const LineFeature& f : raw) {
    bool merged = false;
    for (LineFeature& g : out.lines) {
      if (AngleDistance(f.theta, g.theta) < p.merge_theta &&
          std::abs(f.rho - g.rho) < p.merge_rho && f.t0 <= g.t1 + p.max_gap &&
          f.t1 >= g.t0 - p.max_gap) {
        g.t0 = std::min(g.t0, f.t0);
        g.t1 = std::max(g.t1, f.t1);
        merged = true;
        break;
      }
    }
    if (!merged) out.lines.push_back(f);
  }
  return out;
}

}  // namespace dsloc
