// A scripted robot motion: consecutive segments of constant commanded twist.
// Source: dsloc scenario schema (scenarios/README.md), like UMBmark's scripted square runs.
#pragma once

#include <vector>

#include "robots/twist.h"

namespace dsloc {

struct MotionSegment {
  double duration;  // s
  Twist twist;
};

struct MotionScript {
  std::vector<MotionSegment> segments;
  bool loop = false;
  // The command at time t (zero after the last segment unless looping).
  Twist At(double t) const {
    double total = 0.0;
    for (const auto& s : segments) total += s.duration;
    if (segments.empty() || total <= 0.0) return {};
    if (loop) t = t - total * static_cast<double>(static_cast<long long>(t / total));
    double start = 0.0;
    for (const auto& s : segments) {
      if (t < start + s.duration) return s.twist;
      start += s.duration;
    }
    return {};
  }
};

}  // namespace dsloc
