// Path tracking before people: a holonomic robot stopped by someone in its way steps aside after
// a while, within the planner's free space; a differential robot waits.
// Source: scenarios/behaviour_controller.h.
#include "scenarios/behaviour_controller.h"

#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "core/common/random.h"
#include "tests/support/synthetic_scan.h"

namespace dsloc {
namespace {

using Box = std::array<double, 4>;  // x0, y0, x1, y1 in metres

// A 10 m x 2 m corridor along x at 0.05 m (walls in the first and last rows and columns), with
// the cells inside `boxes` occupied as well.
OccupancyGrid Corridor(const std::vector<Box>& boxes = {}) {
  OccupancyGrid g(200, 40, 0.05, {}, Cell::kFree);
  for (int x = 0; x < 200; ++x) {
    for (int y = 0; y < 40; ++y) {
      const double cx = (x + 0.5) * 0.05, cy = (y + 0.5) * 0.05;
      bool occupied = x == 0 || y == 0 || x == 199 || y == 39;
      for (const Box& b : boxes) {
        occupied = occupied || (cx > b[0] && cx < b[2] && cy > b[1] && cy < b[3]);
      }
      if (occupied) g.Set({x, y}, Cell::kOccupied);
    }
  }
  return g;
}

RobotDescription Robot(DriveType drive) {
  RobotDescription r;
  r.drive = drive;
  r.radius = 0.3;
  r.limits.max_linear = 0.8;
  return r;
}

// The commands, one per 0.1 s from t = 0, over `seconds` for a robot standing at `pose` (laser at
// its centre) with a person just ahead of it, the scan cast in `world`, the planner on `map`.
std::vector<Twist> StandBeforeAPerson(const OccupancyGrid& map, DriveType drive, Pose2 pose,
                                      double seconds) {
  const OccupancyGrid world =
      Corridor({{pose.x + 0.33, pose.y - 0.15, pose.x + 0.63, pose.y + 0.15}});
  Rng rng(1);
  const LaserScan scan = SimulateScan(world, pose, 0.0, rng);
  BehaviourController c(map, Robot(drive), BehaviourSpec{{{8.0, pose.y}}, true, 0.5, 0.4}, 1);
  LocalizerStep step;
  step.behaviour = Behaviour::kPathTracking;
  step.position = pose;
  std::vector<Twist> commands;
  for (int tick = 0; tick * 0.1 < seconds - 1e-9; ++tick) {
    commands.push_back(c.Command(step, scan, {}, tick * 0.1));
  }
  return commands;
}

bool Stands(const Twist& t) { return t.vx == 0.0 && t.vy == 0.0; }

TEST(BehaviourController, AHolonomicRobotStepsAsideAfterStandingBeforeAPerson) {
  const std::vector<Twist> run =
      StandBeforeAPerson(Corridor(), DriveType::kOmni, {3.0, 1.2, 0.0}, 5.0);
  for (int tick = 0; tick < 15; ++tick) EXPECT_TRUE(Stands(run[tick])) << tick;
  // 1.5 s stopped: sideways to the right, where the corridor has 0.85 m against 0.45 m.
  for (int tick = 15; tick < 45; ++tick) {
    EXPECT_NEAR(run[tick].vx, 0.0, 1e-9) << tick;
    EXPECT_NEAR(run[tick].vy, -0.3, 1e-9) << tick;
    EXPECT_EQ(run[tick].w, 0.0) << tick;
  }
  // 3 s aside; the person still there: stopped again.
  EXPECT_TRUE(Stands(run[45]));
}

TEST(BehaviourController, ADifferentialRobotWaits) {
  const std::vector<Twist> run =
      StandBeforeAPerson(Corridor(), DriveType::kDifferential, {3.0, 1.2, 0.0}, 5.0);
  for (std::size_t tick = 0; tick < run.size(); ++tick) {
    EXPECT_TRUE(Stands(run[tick])) << tick;
  }
}

TEST(BehaviourController, NoStepOutOfThePlannersFreeSpace) {
  // Low cabinets along both walls (in the map, below the laser) leave the planner a lane at
  // y in [0.975, 1.175]: the scan has more room on the right (0.70 m against 0.60 m), but a step
  // there would leave the planner's free space, so the robot stands.
  const OccupancyGrid map = Corridor({{0.0, 0.0, 10.0, 0.65}, {0.0, 1.5, 10.0, 2.0}});
  const std::vector<Twist> run = StandBeforeAPerson(map, DriveType::kOmni, {3.0, 1.05, 0.0}, 3.0);
  for (std::size_t tick = 0; tick < run.size(); ++tick) {
    EXPECT_TRUE(Stands(run[tick])) << tick;
    EXPECT_NE(run[tick].w, 0.3) << tick;  // a path was found (none: turn on the spot)
  }
  // The same corridor without the cabinet: the step is taken.
  const std::vector<Twist> open =
      StandBeforeAPerson(Corridor(), DriveType::kOmni, {3.0, 1.05, 0.0}, 3.0);
  EXPECT_LT(open[15].vy, -0.1);
}

}  // namespace
}  // namespace dsloc
