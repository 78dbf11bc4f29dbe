// GoogleTest matchers for poses: PoseNear(expected, metres, radians) and VecNear.
// Source: dsloc test conventions (domain matchers instead of raw EXPECT_NEAR triples).
#pragma once

#include <gmock/gmock.h>

#include <ostream>

#include "core/common/pose2.h"

namespace dsloc {

inline void PrintTo(const Pose2& p, std::ostream* os) {
  *os << "(x=" << p.x << ", y=" << p.y << ", theta=" << p.theta << ")";
}
inline void PrintTo(const Vec2& v, std::ostream* os) { *os << "(" << v.x << ", " << v.y << ")"; }

MATCHER_P3(PoseNear, expected, metres, radians,
           "is within " + ::testing::PrintToString(metres) + " m and " +
               ::testing::PrintToString(radians) + " rad of " +
               ::testing::PrintToString(expected)) {
  const double d = Distance(arg, expected);
  const double a = AngleDistance(arg.theta, expected.theta);
  *result_listener << "off by " << d << " m and " << a << " rad";
  return d <= metres && a <= radians;
}

MATCHER_P2(VecNear, expected, metres,
           "is within " + ::testing::PrintToString(metres) + " m of " +
               ::testing::PrintToString(expected)) {
  const double d = (arg - expected).Norm();
  *result_listener << "off by " << d << " m";
  return d <= metres;
}

}  // namespace dsloc
