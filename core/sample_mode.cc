// Mode of a weighted sample set by pose-cell weight sums.
// Source: Lee & Chung (2006) Sec. III-D; ordered binning for determinism.
#include "core/sample_mode.h"

#include <cmath>
#include <map>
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
                std::lround(std::floor((NormalizeAngle(p.theta) + M_PI) / cell_theta))};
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

}  // namespace dsloc
