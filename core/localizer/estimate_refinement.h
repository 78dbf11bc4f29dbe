// Refinement of a local estimate on the map's distance field: the scan's points matched in a small
// window around it (correlative search, then Gauss-Newton), kept when the reliability rises.
// Source: beyond Lee & Chung (2006); core/mapping/scan_match_field.h (Olson 2009, Hector SLAM);
// Zhang, Kaess & Singh (2016) on degeneracy.
#pragma once

#include <optional>
#include <vector>

#include "core/common/pose2.h"
#include "core/map/occupancy_grid.h"
#include "core/mapping/reference_field.h"
#include "core/mapping/scan_match_field.h"

namespace dsloc {

// With sparse scans (a real log: one scan every 1-3 s, up to 1 m and 30 deg of odometry between
// two) the samples around the robot lie centimetres to decimetres apart and the best of them is
// 0.1-0.3 m and a few degrees off; at that error a third of the beams miss the 10 % range band
// and the paper's reliability falls below 50 % at a right estimate. Off by default.
struct EstimateRefinementParams {
  bool enabled = false;
  double window_xy = 0.15;    // m, half-width of the correlative window
  double window_theta = 0.1;  // rad
};

// Throws std::invalid_argument naming the key for non-finite or out-of-range values.
void ValidateEstimateRefinementParams(const EstimateRefinementParams& p);

class EstimateRefiner {
 public:
  // The distance field of the map's occupied cells (built once).
  EstimateRefiner(const OccupancyGrid& map, const EstimateRefinementParams& p);

  // The estimate (base_link in the map) matched with the scan's end points (base_link); along a
  // direction the matched points do not constrain (a corridor's length) the position stays.
  Pose2 Refine(const std::vector<Vec2>& points_in_base, const Pose2& estimate) const;

 private:
  ReferenceField field_;
  FieldMatchParams match_;
};

}  // namespace dsloc
