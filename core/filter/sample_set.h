// Weighted pose samples of the particle filter and their determinism hash.
// Source: Lee & Chung (2006) eq. (1) (sample state s); MCL (Dellaert et al. 1999).
#pragma once

#include <cstdint>
#include <vector>

#include "core/common/pose2.h"
#include "core/common/random.h"

namespace dsloc {

struct Sample {
  Pose2 pose;
  double weight = 0.0;
};

using SampleSet = std::vector<Sample>;

inline std::vector<Pose2> Poses(const SampleSet& samples) {
  std::vector<Pose2> out;
  out.reserve(samples.size());
  for (const Sample& s : samples) out.push_back(s.pose);
  return out;
}

// FNV-1a over (x, y, theta, weight) of every sample in order: same seed -> same hash.
inline std::uint64_t HashSamples(const SampleSet& samples) {
  Fnv1a h;
  h.AddU64(samples.size());
  for (const Sample& s : samples) {
    h.AddDouble(s.pose.x);
    h.AddDouble(s.pose.y);
    h.AddDouble(s.pose.theta);
    h.AddDouble(s.weight);
  }
  return h.Digest();
}

}  // namespace dsloc
