// The map-frame end point of one laser beam: the sensor pose, the beam's angle in the laser frame
// and a range. Source: the laser model of core/common/laser_scan.h (BeamAngle).
#pragma once

#include <cmath>

#include "core/common/pose2.h"

namespace dsloc::internal {

inline Vec2 BeamEnd(const Pose2& sensor, double beam_angle, double range) {
  const double a = sensor.theta + beam_angle;
  return sensor.Translation() + Vec2{range * std::cos(a), range * std::sin(a)};
}

}  // namespace dsloc::internal
