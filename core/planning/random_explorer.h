// Random motion with obstacle avoidance (behaviour P13): straight legs of random length, turning
// towards open space when something is ahead; uses only the scan, never a pose.
// Source: Lee & Chung (2006) Sec. IV-B ("explored the environment randomly"); Braitenberg wander.
#pragma once

#include "core/common/laser_scan.h"
#include "core/common/pose2.h"
#include "core/common/random.h"
#include "core/common/twist.h"

namespace dsloc {

struct ExplorerParams {
  double speed = 0.4;            // m/s
  double turn_speed = 0.8;       // rad/s
  double robot_radius = 0.4;     // m
  double stop_distance = 0.6;    // m of free space wanted ahead of the robot's front
  double mean_leg_time = 8.0;    // s; straight legs last U(0.5, 1.5) * this
  double max_random_turn = 1.6;  // rad
};

class RandomExplorer {
 public:
  RandomExplorer(const ExplorerParams& p, Rng rng) : p_(p), rng_(rng) {}
  // The command for the scan taken at `now` (s); `laser` is the laser's pose in base_link.
  Twist Command(const LaserScan& scan, const Pose2& laser, double now);

 private:
  // The body-frame bearing of the most open direction of the scan.
  double OpenBearing(const LaserScan& scan, const Pose2& laser) const;

  ExplorerParams p_;
  Rng rng_;
  enum class Mode { kForward, kTurn } mode_ = Mode::kForward;
  double mode_until_ = -1.0;
  double turn_rate_ = 0.0;
};

}  // namespace dsloc
