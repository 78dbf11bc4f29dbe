// The pre-registered feature map of line features (rho, theta, extent) that the ASF matches.
// Source: Lee & Chung (2006) Sec. II-B (refHT) and II-C (feature map building).
#pragma once

#include <optional>
#include <vector>

#include "core/features/scan_lines.h"
#include "core/map/occupancy_grid.h"

namespace dsloc {

// The segment {rho n + t d : t0 <= t <= t1} in the map frame, n = (cos theta, sin theta),
// d = (-sin theta, cos theta), rho >= 0.
struct LineFeature {
  double rho = 0.0;
  double theta = 0.0;
  double t0 = 0.0;
  double t1 = 0.0;
  Vec2 Start() const;
  Vec2 End() const;
  double Length() const { return t1 - t0; }
};

struct FeatureMap {
  std::vector<LineFeature> lines;
};

// The line through a and b (a != b) as a feature with its extent.
LineFeature FeatureFromSegment(Vec2 a, Vec2 b);

// refHT: the feature's line in the frame of `sensor_pose` (rho' >= 0), or nullopt when the
// segment's nearest point is farther than max_range (the sensor cannot see it).
std::optional<ScanLine> ToSensorFrame(const LineFeature& f, const Pose2& sensor_pose,
                                      double max_range);

struct FeatureExtractionParams {
  double min_length = 2.0;  // m, eq. (6)'s wall length
  double max_gap = 0.15;    // m, gaps bridged inside one wall
  double merge_theta = 3.0 * std::numbers::pi / 180.0;
  double merge_rho = 0.15;  // m
};

// Straight walls of the grid's occupied cells (probabilistic Hough on the occupied image, then
// near-duplicate segments of thick walls merged). Deterministic for a given grid.
FeatureMap ExtractFeatureMap(const OccupancyGrid& grid, const FeatureExtractionParams& p = {});

}  // namespace dsloc
