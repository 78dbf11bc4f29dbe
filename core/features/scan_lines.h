// Line features of one scan by the Hough transform (scanHT of eq. (4)) and the tests (5)-(6).
// Source: Lee & Chung (2006) Sec. II-B and III-B; OpenCV cv::HoughLinesPointSet.
#pragma once

#include <numbers>
#include <vector>

#include "core/common/laser_scan.h"

namespace dsloc {

// A line {q : q . (cos theta, sin theta) = rho} in the sensor frame, rho >= 0.
struct ScanLine {
  double rho = 0.0;
  double theta = 0.0;
  int votes = 0;  // scan points on the line
};

struct HoughParams {
  double rho_step = 0.05;                        // m
  double theta_step = std::numbers::pi / 360.0;  // rad (0.5 deg)
  int max_lines = 16;
  double vote_angle_deg = 45.0;  // eq. (5): votes > vote_angle_deg / angular_resolution
  double min_wall_length = 2.0;  // eq. (6): 2 pi rho theta / 360 > 2 m
  double suppress_theta = 5.0 * std::numbers::pi / 180.0;  // weaker lines this close are dropped
  double suppress_rho = 0.3;                               // m
};

// eq. (5): votes > vote_angle_deg / angular_resolution_deg.
bool PassesVoteTest(const ScanLine& line, double angular_resolution_deg, const HoughParams& p);
// eq. (6): 2 pi rho theta / 360 deg > min_wall_length, theta = votes * angular_resolution_deg.
bool PassesLengthTest(const ScanLine& line, double angular_resolution_deg, const HoughParams& p);

// Hough lines of the scan's valid returns that pass eq. (5) and (6), strongest first, with
// near-duplicates (within suppress_theta and suppress_rho of a stronger line) removed.
std::vector<ScanLine> ExtractScanLines(const LaserScan& scan, const HoughParams& p);

}  // namespace dsloc
