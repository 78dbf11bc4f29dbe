// A* path planning on an occupancy grid with the robot's radius inflated and a soft clearance
// cost, plus line-of-sight path shortening. Source: Hart, Nilsson & Raphael (1968); ROS
// costmap_2d inflation (lethal radius + decaying cost) in simplified form.
#pragma once

#include <vector>

#include "core/map/occupancy_grid.h"

namespace dsloc {

struct PlannerParams {
  double robot_radius = 0.4;    // m; cells closer than this to an obstacle are not traversable
  double clearance = 0.4;       // m beyond the radius over which an extra cost decays to zero
  double clearance_cost = 3.0;  // extra cost factor right at the inflated border
};

class GridPlanner {
 public:
  // Occupied and unknown cells are obstacles; outside the grid is not traversable.
  GridPlanner(const OccupancyGrid& map, const PlannerParams& params);

  // Waypoints from start to goal (start first, goal last), shortened by line of sight; empty when
  // the goal is unreachable or not traversable. A start inside the inflated zone may leave it.
  std::vector<Vec2> Plan(Vec2 start, Vec2 goal) const;
  bool Traversable(Vec2 p) const;
  // Metres from p to the nearest obstacle cell centre (0 outside the grid).
  double Clearance(Vec2 p) const;

 private:
  double CellCost(int index) const;
  bool LineOfSight(Vec2 a, Vec2 b) const;

  OccupancyGrid map_;
  PlannerParams params_;
  std::vector<float> clearance_;   // metres, per cell
  std::vector<double> cell_cost_;  // CellCost of every cell
};

}  // namespace dsloc
