// Weight normalisation with numeric guards (eta of eq. (1)) and the effective sample size.
// Source: Lee & Chung (2006) eq. (1); Liu (1996), effective sample size of importance weights.
#pragma once

#include <vector>

namespace dsloc {

struct NormalizedWeights {
  std::vector<double> weights;  // sum to 1 (empty input -> empty)
  bool degenerate = false;      // true when no usable weight existed and uniform weights were used
};

// eta of eq. (1). NaN, infinite or negative likelihoods count as 0; if every likelihood is 0 (or
// the sum overflows), the result is uniform and flagged degenerate so the caller can react.
NormalizedWeights Normalize(const std::vector<double>& likelihoods);

// 1 / sum(w^2) of normalised weights.
double EffectiveSampleSize(const std::vector<double>& weights);

}  // namespace dsloc
