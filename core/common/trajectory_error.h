// Absolute trajectory error of estimated poses against reference poses (same frame, same index).
// Source: Sturm et al. (2012) ATE, without the alignment step (both start at the same pose).
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/common/pose2.h"

namespace dsloc {

struct TrajectoryError {
  double mean = 0.0;        // m
  double rmse = 0.0;        // m
  double max = 0.0;         // m
  double mean_theta = 0.0;  // rad
  int count = 0;
};

inline TrajectoryError CompareTrajectories(const std::vector<Pose2>& est,
                                           const std::vector<Pose2>& ref) {
  TrajectoryError e;
  const std::size_t n = std::min(est.size(), ref.size());
  double sq = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double d = Distance(est[i], ref[i]);
    e.mean += d;
    sq += d * d;
    e.max = std::max(e.max, d);
    e.mean_theta += AngleDistance(est[i].theta, ref[i].theta);
  }
  e.count = static_cast<int>(n);
  if (n > 0) {
    e.mean /= static_cast<double>(n);
    e.mean_theta /= static_cast<double>(n);
    e.rmse = std::sqrt(sq / static_cast<double>(n));
  }
  return e;
}

}  // namespace dsloc
