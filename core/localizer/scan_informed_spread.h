// The scan-informed spread: n samples for a global (re-)search, drawn by SIR from k n uniform ones.
// Source: sampling importance resampling; sensor resetting (Lenser & Veloso 2000), Mixture MCL.
#pragma once

#include "core/common/random.h"
#include "core/filter/sample_set.h"
#include "core/map/occupancy_grid.h"
#include "core/sensor_model/similarity.h"

namespace dsloc {

struct SpreadSource {
  const OccupancyGrid& map;  // the samples lie in its free space
  const Similarity& scorer;  // RISF on the update beams
  Pose2 laser_in_base;       // sample pose -> sensor pose
  int candidates = 1;        // k; 1 draws the n samples uniformly
};

// With k > 1: k n poses uniform over free space, weighed by `obs` and resampled to n (low
// variance), i.e. the first update of a k-times larger uniform sample set; the weights are then
// uniform again. All draws come from `rng`. n < 1 gives one uniform sample.
SampleSet ScanInformedSpread(const SpreadSource& source, int n, const Observation& obs, Rng& rng);

}  // namespace dsloc
