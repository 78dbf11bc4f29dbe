// The (odometry, scan) sequence of a CARMEN log or a simulated scenario, with reference poses.
// Source: dsloc issue 5 (`dsloc map build <log|sim-scenario>`, `dsloc replay`).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/mapping/map_builder.h"
#include "core/map/occupancy_grid.h"

namespace dsloc::cli {

struct MapSource {
  std::vector<MapInput> inputs;
  std::vector<Pose2> reference;  // corrected log poses or simulated true poses, one per input
  std::vector<double> times;     // s since the first scan
  Pose2 laser_mount;
  std::optional<OccupancyGrid> truth;  // simulated runs: the world rasterised
  int skipped_lines = 0;
};

// `.yaml`: a sim scenario (run headless, first laser); anything else: a CARMEN log (.gz read
// directly). Throws InputError for bad files.
MapSource LoadMapSource(const std::string& path, bool skip_malformed);

}  // namespace dsloc::cli
