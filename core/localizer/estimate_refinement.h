// Refinement of a local estimate: the scan matched on the map's distance field around it.
// Source: beyond Lee & Chung (2006); core/mapping/scan_match_field.h; Zhang et al. (2016).
#pragma once

#include <optional>
#include <vector>

#include "core/common/pose2.h"
#include "core/map/occupancy_grid.h"
#include "core/mapping/reference_field.h"
#include "core/mapping/scan_match_field.h"

namespace dsloc {

// For logs with sparse scans (one every few seconds, a metre or more of odometry between two):
// there the samples around the robot lie far apart, the best of them is off by more than the
// paper's 10 % range band allows on many beams, and the reliability falls at a right estimate
// (measured: core/MAPPING.md, "Replay of the real logs"). Off by default.
struct EstimateRefinementParams {
  bool enabled = false;
  double window_xy = 0.15;    // m, half-width of the correlative window
  double window_theta = 0.1;  // rad
};

// Throws std::invalid_argument naming the key for non-finite or out-of-range values.
void ValidateEstimateRefinementParams(const EstimateRefinementParams& p);

// `shift` without its part along the direction the information [[ixx, ixy], [ixy, iyy]]
// constrains least, when that direction's eigenvalue is below `ratio` times the other's
// (degeneracy, Zhang, Kaess & Singh 2016: a corridor's length).
Vec2 ConstrainedShift(double ixx, double ixy, double iyy, Vec2 shift, double ratio);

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
