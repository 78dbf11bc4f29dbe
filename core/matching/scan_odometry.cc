// Odometry from the laser alone: each scan matched against the map around the robot's last
// estimate, or against the scan before it. Source: Hess et al. (2016) branch and bound (Sec. V).
#include "core/matching/scan_odometry.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace dsloc {
namespace {

// The previous scan's end points are rasterised this far around it, at the score grid's cells.
constexpr double kScanGridHalf = 25.0;  // m
constexpr int kScanGridPoints = 1000;

void Require(bool ok, const std::string& key, const std::string& expected) {
  if (!ok) throw std::invalid_argument("scan odometry " + key + ": expected " + expected);
}

}  // namespace

void ValidateScanOdometryParams(const ScanOdometryParams& p) {
  Require(std::isfinite(p.window_xy) && p.window_xy > 0.0 && p.window_xy <= 10.0, "window_xy",
          "a number in (0, 10] m");
  Require(
      std::isfinite(p.window_theta) && p.window_theta > 0.0 && p.window_theta <= std::numbers::pi,
      "window_theta", "a number in (0, pi] rad");
  Require(p.max_points >= 1 && p.max_points <= 10000, "max_points",
          "an integer in [1, 10000], got " + std::to_string(p.max_points));
}

std::optional<Pose2> MotionBetweenScans(const LaserScan& before, const LaserScan& after,
                                        const Pose2& laser_in_base, const ScanOdometryParams& p) {
  ValidateScanOdometryParams(p);
  const GlobalMatchParams mp;
  const double res = mp.grid.resolution;
  const int cells = static_cast<int>(std::lround(2.0 * kScanGridHalf / res));
  OccupancyGrid grid(cells, cells, res, Pose2{-kScanGridHalf, -kScanGridHalf, 0.0}, Cell::kFree);
  for (const Vec2& q : ScanPointsInBase(before, laser_in_base, kScanGridPoints)) {
    const CellIndex c = grid.WorldToCell(q);
    if (grid.Contains(c)) grid.Set(c, Cell::kOccupied);
  }
  const GlobalScanMatcher matcher(grid, mp);
  const std::optional<MatchCandidate> m =
      matcher.Best(ScanPointsInBase(after, laser_in_base, p.max_points), 0.0,
                   {Pose2{}, p.window_xy, p.window_theta});
  if (!m) return std::nullopt;
  return m->pose;
}

ScanOdometry::ScanOdometry(const OccupancyGrid& map, const Pose2& laser_in_base,
                           const ScanOdometryParams& p)
    : p_((ValidateScanOdometryParams(p), p)), laser_in_base_(laser_in_base) {
  map_matcher_.emplace(map, GlobalMatchParams{});
}

ScanOdometry::ScanOdometry(const Pose2& laser_in_base, const ScanOdometryParams& p)
    : p_((ValidateScanOdometryParams(p), p)), laser_in_base_(laser_in_base) {}

Pose2 ScanOdometry::Next(const LaserScan& scan, const std::optional<Pose2>& estimate) {
  if (previous_) {
    std::optional<Pose2> motion;
    if (estimate) {
      if (!map_matcher_) throw std::logic_error("scan odometry: an estimate but no map");
      const std::optional<MatchCandidate> m =
          map_matcher_->Best(ScanPointsInBase(scan, laser_in_base_, p_.max_points), 0.0,
                             {*estimate, p_.window_xy, p_.window_theta});
      if (m) motion = Between(*estimate, m->pose);
    } else {
      motion = MotionBetweenScans(*previous_, scan, laser_in_base_, p_);
    }
    if (motion) odometry_ = odometry_ * *motion;
  }
  previous_ = scan;
  return odometry_;
}

}  // namespace dsloc
