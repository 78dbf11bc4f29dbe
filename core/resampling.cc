// Weight normalisation with numeric guards and low-variance (systematic) resampling.
// Source: Thrun et al., Probabilistic Robotics (2005), Table 4.4 (Low_variance_sampler).
#include "core/resampling.h"

#include <cmath>
#include <stdexcept>

namespace dsloc {

NormalizedWeights Normalize(const std::vector<double>& likelihoods) {
  NormalizedWeights out{std::vector<double>(likelihoods.size(), 0.0), false};
  if (likelihoods.empty()) return out;
  double sum = 0.0;
  for (std::size_t i = 0; i < likelihoods.size(); ++i) {
    const double l = likelihoods[i];
    out.weights[i] = std::isfinite(l) && l > 0.0 ? l : 0.0;
    sum += out.weights[i];
  }
  if (!(sum > 0.0) || !std::isfinite(sum)) {
    out.weights.assign(likelihoods.size(), 1.0 / static_cast<double>(likelihoods.size()));
    out.degenerate = true;
    return out;
  }
  for (double& w : out.weights) w /= sum;
  return out;
}

double EffectiveSampleSize(const std::vector<double>& weights) {
  double sq = 0.0;
  for (double w : weights) sq += w * w;
  return sq > 0.0 ? 1.0 / sq : 0.0;
}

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
