// Branch-and-bound scan matching over a whole map (or a window of it): the pose whose scan points
// score highest on the score grid, found exactly at the grid's resolution and a heading step.
// Source: Hess et al. (2016), Real-time loop closure in 2D LIDAR SLAM, Sec. V (Algorithm 3).
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "core/common/laser_scan.h"
#include "core/common/pose2.h"
#include "core/matching/score_grid.h"

namespace dsloc {

namespace internal {
class MaxPyramid;
}

struct GlobalMatchParams {
  ScoreGridParams grid;
  double angular_step = 0.0175;  // rad between the headings tried (1 deg)
  int depth = 7;                 // branch-and-bound height: roots cover 2^depth cells a side
  int max_points = 90;           // scan points scored (evenly spread over the valid returns)
};

// Throws std::invalid_argument naming the key for non-finite or out-of-range values.
void ValidateGlobalMatchParams(const GlobalMatchParams& p);

// Where to search: the whole map (all headings), or a window around a pose.
struct MatchWindow {
  std::optional<Pose2> centre;  // none: the whole map
  double half_xy = 0.0;         // m
  double half_theta = 0.0;      // rad
};

// Poses within `radius` and `angle` of `pose` are not candidates (the rival search).
struct MatchExclusion {
  Pose2 pose;
  double radius = 1.0;  // m
  double angle = 0.52;  // rad
};

struct MatchCandidate {
  Pose2 pose;          // of the base, map frame
  double score = 0.0;  // mean grid score of the points, 0..1
};

class GlobalScanMatcher {
 public:
  GlobalScanMatcher(const OccupancyGrid& map, const GlobalMatchParams& p);
  ~GlobalScanMatcher();

  // The best candidate in `window` (robot centre on a free cell, not excluded) whose score is
  // above `min_score`; none if no candidate beats it. `points` are scan endpoints in base_link.
  std::optional<MatchCandidate> Best(const std::vector<Vec2>& points, double min_score,
                                     const MatchWindow& window,
                                     const std::optional<MatchExclusion>& exclusion = {}) const;

  const ScoreGrid& grid() const { return grid_; }
  const GlobalMatchParams& params() const { return p_; }

 private:
  GlobalMatchParams p_;
  ScoreGrid grid_;
  std::unique_ptr<internal::MaxPyramid> pyramid_;
};

// At most `max_points` endpoints of the scan's valid returns, evenly spread, in base_link.
std::vector<Vec2> ScanPointsInBase(const LaserScan& scan, const Pose2& laser_in_base,
                                   int max_points);

}  // namespace dsloc
