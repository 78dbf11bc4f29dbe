// ROS map_server map files: a PGM or PNG image plus a YAML description, load and save.
// Source: ROS map_server / nav2_map_server map format (trinary mode, negate, thresholds, origin).
#pragma once

#include <string>
#include <vector>

#include "core/io/output_batch.h"
#include "core/map/occupancy_grid.h"

namespace dsloc {

// Loads a map_server YAML file and the image it names (resolved beside the YAML file).
// Keys: image, resolution, origin [x, y, yaw], negate (0/1/true/false), occupied_thresh,
// free_thresh, mode (only "trinary"; dsloc grids hold three states). Pixel p in [0, 255] gives
// occupancy probability occ = (255 - p) / 255 (negate: p / 255); occ > occupied_thresh ->
// occupied, occ < free_thresh -> free, else unknown. Image row 0 is the top (largest y) row.
// Throws InputError naming the file and the key or byte offset on any malformed input.
OccupancyGrid LoadMapServerMap(const std::string& yaml_path);

// Adds `<yaml_path>` and a binary PGM beside it (same stem, ".pgm") to `batch`, the way
// map_saver writes them: occupied 0, free 254, unknown 205, occupied_thresh 0.65, free_thresh
// 0.196, negate 0, trinary. Nothing is in place before batch.Commit(). Throws InputError.
void AddMapServerMap(OutputBatch& batch, const OccupancyGrid& grid, const std::string& yaml_path);
// AddMapServerMap and Commit: both files, or neither. Throws InputError.
void SaveMapServerMap(const OccupancyGrid& grid, const std::string& yaml_path);

// The files a map_server map reads: the YAML and, when it names one, its image (for the rule
// that an output never replaces an input).
std::vector<std::string> MapServerFiles(const std::string& yaml_path);

}  // namespace dsloc
