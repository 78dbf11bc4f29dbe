// The spatial variance of the sample set, v(s), that separates global positioning from tracking.
// Source: Lee & Chung (2006) eq. (7).
#pragma once

#include "core/filter/sample_set.h"

namespace dsloc {

// eq. (7): v(s) = sum((x - mean_x)^2 + (y - mean_y)^2) / N over the samples (unweighted), m^2.
double SampleVariance(const SampleSet& samples);

}  // namespace dsloc
