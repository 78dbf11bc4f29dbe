// The estimate of a weighted sample set: mode by pose-cell weight sums, mean near a sample.
// Source: Lee & Chung (2006) Sec. III-D; ordered binning for determinism.
#include "core/filter/sample_mode.h"

#include <cmath>
#include <map>
#include <numbers>
#include <tuple>

namespace dsloc {

Pose2 ModeSample(const SampleSet& samples, double cell_xy, double cell_theta) {
  if (samples.empty()) return {};
  using Key = std::tuple<long, long, long>;
  struct Bin {
    double weight = 0.0;
    std::size_t best = 0;  // index of the heaviest sample in the bin
  };
  std::map<Key, Bin> bins;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const Pose2& p = samples[i].pose;
    const Key k{std::lround(std::floor(p.x / cell_xy)), std::lround(std::floor(p.y / cell_xy)),
                std::lround(std::floor((NormalizeAngle(p.theta) + std::numbers::pi) / cell_theta))};
    auto [it, inserted] = bins.try_emplace(k, Bin{0.0, i});
    Bin& b = it->second;
    b.weight += samples[i].weight;
    if (samples[i].weight > samples[b.best].weight) b.best = i;
  }
  const Bin* top = nullptr;
  for (const auto& [key, b] : bins) {
    if (top == nullptr || b.weight > top->weight) top = &b;
  }
  return samples[top->best].pose;
}

Pose2 ModeEstimate(const SampleSet& samples, const Pose2& best) {
  double w = 0.0, x = 0.0, y = 0.0, c = 0.0, s = 0.0;
  for (const Sample& q : samples) {
    if (Distance(q.pose, best) > 0.5 || AngleDistance(q.pose.theta, best.theta) > 0.35) continue;
    w += q.weight;
    x += q.weight * q.pose.x;
    y += q.weight * q.pose.y;
    c += q.weight * std::cos(q.pose.theta);
    s += q.weight * std::sin(q.pose.theta);
  }
  if (!(w > 0.0)) return best;
  return {x / w, y / w, std::atan2(s, c)};
}

}  // namespace dsloc
