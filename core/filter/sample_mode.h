// The estimate of a weighted sample set: the mode sample (heaviest pose cell) and the mean near it.
// Source: Lee & Chung (2006) Sec. III-D ("the sample with the highest probability").
#pragma once

#include <numbers>

#include "core/common/pose2.h"
#include "core/filter/sample_set.h"

namespace dsloc {

// After resampling every weight is equal and "the highest weight" names an arbitrary sample; the
// probability is then carried by how many samples lie together. So the samples are binned into
// cells of cell_xy x cell_xy metres x cell_theta radians, the cell with the largest weight sum
// wins (ties: the lower cell key), and within it the highest-weight sample (ties: the first).
Pose2 ModeSample(const SampleSet& samples, double cell_xy = 0.5,
                 double cell_theta = std::numbers::pi / 4);

// The estimate (Sec. III-D: "taken by the sample with the highest probability"), refined as the
// weighted mean of the samples within 0.5 m and 0.35 rad of `best`: still the mode of the
// distribution, without the jitter of one sample's pose; `best` if no sample lies that close.
Pose2 ModeEstimate(const SampleSet& samples, const Pose2& best);

}  // namespace dsloc
