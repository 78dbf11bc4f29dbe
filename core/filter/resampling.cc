// Low-variance (systematic) resampling.
// Source: Thrun et al., Probabilistic Robotics (2005), Table 4.4 (Low_variance_sampler).
#include "core/filter/resampling.h"

#include <stdexcept>

namespace dsloc {

SampleSet LowVarianceResample(const SampleSet& samples, int n, Rng& rng) {
  if (n < 1) throw std::invalid_argument("LowVarianceResample: n must be >= 1");
  if (samples.empty()) return {};
  std::vector<double> l;
  l.reserve(samples.size());
  for (const Sample& s : samples) l.push_back(s.weight);
  const std::vector<double> w = Normalize(l).weights;
  SampleSet out;
  out.reserve(static_cast<std::size_t>(n));
  const double step = 1.0 / n;
  const double r = rng.Uniform() * step;
  double c = w[0];
  std::size_t i = 0;
  for (int m = 0; m < n; ++m) {
    const double u = r + m * step;
    while (u > c && i + 1 < w.size()) c += w[++i];
    out.push_back({samples[i].pose, step});
  }
  return out;
}

}  // namespace dsloc
