// One simulated run: world, robot, crowd, advanced in integer ticks at a fixed physics rate with
// sensors on fixed phases. Source: dsloc determinism rules (README.md, Determinism).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "robots/robot_description.h"
#include "sim/crowd.h"
#include "sim/physics_world.h"
#include "sim/robot_body.h"
#include "sim/world_description.h"

namespace dsloc {

struct SimConfig {
  WorldDescription world;
  std::optional<OccupancyGrid> bitmap;  // decoded world.bitmap_yaml, if any
  RobotDescription robot;
  Pose2 start;
  CrowdSpec crowd;
  std::uint64_t seed = 1;
  int physics_hz = 100;
};

struct ScanEvent {
  std::int64_t tick;
  int laser;  // index into the robot's lasers
  SimulatedScan scan;
  Pose2 true_pose;
  Pose2 odometry_pose;
};

class Simulation {
 public:
  explicit Simulation(const SimConfig& config);

  void Command(const Twist& twist) { robot_->Command(twist); }
  // Advances one tick; returns the scans taken at the end of it (lasers on their phases).
  std::vector<ScanEvent> Step();

  std::int64_t tick() const { return tick_; }
  double time() const { return static_cast<double>(tick_) * dt_; }
  double dt() const { return dt_; }
  int physics_hz() const { return hz_; }
  RobotBody& robot() { return *robot_; }
  const RobotBody& robot() const { return *robot_; }
  const Crowd& crowd() const { return crowd_; }
  const PhysicsWorld& world() const { return *world_; }
  // Ticks between two scans of laser i, and the tick phase it fires on.
  int LaserPeriod(int i) const { return periods_[static_cast<std::size_t>(i)]; }

 private:
  int hz_;
  double dt_;
  std::int64_t tick_ = 0;
  std::unique_ptr<PhysicsWorld> world_;
  std::unique_ptr<RobotBody> robot_;
  Crowd crowd_;
  int force_period_;  // ticks between two social-force evaluations
  std::vector<int> periods_;
  std::vector<int> phases_;
};

}  // namespace dsloc
