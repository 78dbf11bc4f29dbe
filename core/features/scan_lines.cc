// Line features of one scan by the Hough transform (scanHT of eq. (4)) and the tests (5)-(6).
// Source: Lee & Chung (2006) eq. (5)-(6); OpenCV HoughLinesPointSet (votes, rho, theta).
#include "core/features/scan_lines.h"

#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/common/pose2.h"

namespace dsloc {

bool PassesVoteTest(const ScanLine& line, double angular_resolution_deg, const HoughParams& p) {
  return line.votes > p.vote_angle_deg / angular_resolution_deg;  // eq. (5)
}

bool PassesLengthTest(const ScanLine& line, double angular_resolution_deg, const HoughParams& p) {
  const double theta_deg = line.votes * angular_resolution_deg;
  return 2.0 * std::numbers::pi * line.rho * theta_deg / 360.0 > p.min_wall_length;  // eq. (6)
}

std::vector<ScanLine> ExtractScanLines(const LaserScan& scan, const HoughParams& p) {
  std::vector<cv::Point2f> points;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    if (!scan.IsValid(i)) continue;
    const double a = scan.BeamAngle(i), r = scan.ranges[i];
    points.emplace_back(static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a)));
  }
  const double res_deg = std::abs(scan.angle_increment) * 180.0 / std::numbers::pi;
  if (points.size() < 2 || !(res_deg > 0.0)) return {};
  const int min_votes = static_cast<int>(std::floor(p.vote_angle_deg / res_deg));
  const double max_rho = std::max(scan.range_max, 1.0);
  cv::Mat lines;
  cv::HoughLinesPointSet(points, lines, p.max_lines * 4, min_votes, -max_rho, max_rho, p.rho_step,
                         0.0, std::numbers::pi, p.theta_step);
  std::vector<ScanLine> out;
  for (int i = 0; i < lines.rows; ++i) {
    const cv::Vec3d v = lines.at<cv::Vec3d>(i, 0);
    ScanLine l{v[1], v[2], static_cast<int>(v[0])};
    if (l.rho < 0.0) {
      l.rho = -l.rho;
      l.theta += std::numbers::pi;
    }
    l.theta = NormalizeAngle(l.theta);
    if (!PassesVoteTest(l, res_deg, p) || !PassesLengthTest(l, res_deg, p)) continue;
    bool duplicate = false;
    for (const ScanLine& k : out) {
      duplicate = duplicate || (AngleDistance(k.theta, l.theta) < p.suppress_theta &&
                                std::abs(k.rho - l.rho) < p.suppress_rho);
    }
    if (!duplicate) out.push_back(l);
    if (static_cast<int>(out.size()) >= p.max_lines) break;
  }
  return out;
}

}  // namespace dsloc
