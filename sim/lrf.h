// A simulated laser range finder (SICK LMS200-like): height-aware casts on the world's geometry
// and the walkers' discs, Gaussian range noise and dropouts, LaserScan semantics. Source: LMS200.
#pragma once

#include <box2d/box2d.h>

#include "core/common/laser_scan.h"
#include "core/common/random.h"
#include "robots/robot_description.h"
#include "sim/discs_in_view.h"
#include "sim/physics_world.h"

namespace dsloc {

struct ScanStats {
  int beams = 0;
  int returns = 0;          // finite readings
  int pedestrian_hits = 0;  // beams whose true hit is a pedestrian (ground truth, for tests)
  int robot_hits = 0;
  double min_range = 0.0;   // of finite readings; +inf when none
  double mean_range = 0.0;  // of finite readings; 0 when none
};

struct SimulatedScan {
  LaserScan scan;
  ScanStats stats;
};

class Lrf {
 public:
  Lrf(const LaserMount& mount, Rng rng);
  const LaserMount& mount() const { return mount_; }
  // Scans from the laser mounted on a robot at `base` (map frame), ignoring the robot's own body;
  // a beam ends at the world's first visible fixture or at the first of `people` it enters.
  SimulatedScan Scan(const PhysicsWorld& world, const Pose2& base, const b2Body* self,
                     const std::vector<PedestrianDisc>& people = {});

 private:
  LaserMount mount_;
  Rng rng_;
  DiscsInView in_view_;    // reused by every scan
  std::vector<Vec2> fan_;  // unit vectors of the beams in the laser's frame
};

}  // namespace dsloc
