// Weight normalisation with numeric guards and the effective sample size.
// Source: Lee & Chung (2006) eq. (1); Liu (1996), effective sample size of importance weights.
#include "core/common/weights.h"

#include <cmath>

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

}  // namespace dsloc
