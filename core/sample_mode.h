// The sample at the mode of a weighted sample set: the heaviest sample of the heaviest pose cell.
// Source: Lee & Chung (2006) Sec. III-D ("the sample with the highest probability") as density.
#pragma once

#include "core/pose2.h"
#include "core/sample_set.h"

namespace dsloc {

// After resampling every weight is equal and "the highest weight" names an arbitrary sample; the
// probability is then carried by how many samples lie together. So the samples are binned into
// cells of cell_xy x cell_xy metres x cell_theta radians, the cell with the largest weight sum
// wins (ties: the lower cell key), and within it the highest-weight sample (ties: the first).
Pose2 ModeSample(const SampleSet& samples, double cell_xy = 0.5, double cell_theta = 0.785398);

}  // namespace dsloc
