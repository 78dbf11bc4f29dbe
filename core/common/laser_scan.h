// One planar laser scan with sensor_msgs/LaserScan semantics (REP-117: +inf means no return).
// Source: ROS sensor_msgs/LaserScan message definition and REP-117.
#pragma once

#include <cmath>
#include <limits>
#include <vector>

namespace dsloc {

struct LaserScan {
  double angle_min = 0.0;        // rad, angle of beam 0 in the laser frame (counter-clockwise)
  double angle_increment = 0.0;  // rad between beams
  double range_min = 0.0;        // m; readings below are invalid
  double range_max = 0.0;        // m; readings above are invalid
  std::vector<double> ranges;    // m; +inf = no return within range_max, NaN = invalid reading

  double BeamAngle(std::size_t i) const {
    return angle_min + static_cast<double>(i) * angle_increment;
  }
  // A finite reading inside [range_min, range_max].
  bool IsValid(std::size_t i) const {
    const double r = ranges[i];
    return std::isfinite(r) && r >= range_min && r <= range_max;
  }
};

inline constexpr double kNoReturn = std::numeric_limits<double>::infinity();

}  // namespace dsloc
