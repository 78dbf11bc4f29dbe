// Error statistics of one ray caster against another over a set of poses and beams.
// Source: dsloc test/benchmark convention: +inf (no return) is compared as max_range.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/raycast/ray_caster.h"

namespace dsloc {

struct RangeErrorStats {
  double mean = 0.0;
  double p50 = 0.0;
  double p99 = 0.0;
  double max = 0.0;
};

inline RangeErrorStats CompareCasters(const RayCaster& test, const RayCaster& reference,
                                      const std::vector<Pose2>& poses, const BeamFan& fan) {
  std::vector<double> err;
  for (const Pose2& p : poses) {
    const std::vector<double> a = test.Scan(p, fan), b = reference.Scan(p, fan);
    for (std::size_t i = 0; i < a.size(); ++i) {
      const double x = std::min(a[i], fan.max_range), y = std::min(b[i], fan.max_range);
      err.push_back(std::abs(x - y));
    }
  }
  std::sort(err.begin(), err.end());
  RangeErrorStats s;
  if (err.empty()) return s;
  for (double e : err) s.mean += e;
  s.mean /= static_cast<double>(err.size());
  const auto at = [&](double q) {
    return err[std::min(err.size() - 1,
                        static_cast<std::size_t>(q * static_cast<double>(err.size())))];
  };
  s.p50 = at(0.5);
  s.p99 = at(0.99);
  s.max = err.back();
  return s;
}

inline BeamFan PaperFan() {  // 181 beams over 180 degrees, 25 m
  return {-std::numbers::pi / 2, std::numbers::pi / 180.0, 181, 25.0};
}

}  // namespace dsloc
