// A map's agreement with its own scans, without a reference: the share of the mapped end points
// that lie in cells the map holds occupied. Source: core/MAPPING.md ("Choosing the poses").
#pragma once

#include <vector>

#include "core/common/pose2.h"
#include "core/map/occupancy_grid.h"
#include "core/mapping/map_builder.h"

namespace dsloc {

// Every valid reading up to map_range of inputs[i].scan, placed at poses[i] * laser_mount, counts;
// the result is the share of them whose cell in `grid` is occupied (0 without any). Wrong poses
// put the same wall in several places, where the HIMM's misses of the other scans carve it: a
// map built from better poses holds more of its end points.
double EndPointAgreement(const std::vector<MapInput>& inputs, const std::vector<Pose2>& poses,
                         const OccupancyGrid& grid, const Pose2& laser_mount, double map_range);

}  // namespace dsloc
