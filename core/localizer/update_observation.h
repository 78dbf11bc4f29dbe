// The observation a filter update scores: the scan thinned to evenly spread beams (as AMCL's
// max_beams). Source: nav2_amcl beam subsampling; Lee & Chung (2006) eq. (1).
#pragma once

#include "core/common/laser_scan.h"
#include "core/sensor_model/similarity.h"

namespace dsloc {

// Every k-th beam of the scan, k chosen so that at most `beams` remain (0 = all beams).
LaserScan EvenlySpreadBeams(const LaserScan& scan, int beams);

// The observation the filter update scores: `full` with only `beams` evenly spread beams.
Observation UpdateObservation(const Observation& full, int beams);

}  // namespace dsloc
