// Low-variance (systematic) resampling of a weighted sample set.
// Source: Thrun et al., Probabilistic Robotics, Table 4.4.
#pragma once

#include <vector>

#include "core/common/weights.h"
#include "core/filter/sample_set.h"

namespace dsloc {

// Draws n samples with one uniform offset r in [0, 1/n) and pointers r + m/n: sample i is copied
// floor or ceil of n * w_i times. Input weights need not be normalised; output weights are 1/n.
SampleSet LowVarianceResample(const SampleSet& samples, int n, Rng& rng);

}  // namespace dsloc
