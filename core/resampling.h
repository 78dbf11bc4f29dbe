// Weight normalisation with numeric guards and low-variance (systematic) resampling.
// Source: Lee & Chung (2006) eq. (1) (eta); Thrun et al., Probabilistic Robotics, Table 4.4.
#pragma once

#include <vector>

#include "core/sample_set.h"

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

// Draws n samples with one uniform offset r in [0, 1/n) and pointers r + m/n: sample i is copied
// floor or ceil of n * w_i times. Input weights need not be normalised; output weights are 1/n.
SampleSet LowVarianceResample(const SampleSet& samples, int n, Rng& rng);

}  // namespace dsloc
