// A* path planning on an occupancy grid with inflation and a soft clearance cost.
// Source: Hart, Nilsson & Raphael (1968), octile heuristic on an 8-connected grid.
#include "core/planning/grid_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "core/planning/open_list.h"

namespace dsloc {

GridPlanner::GridPlanner(const OccupancyGrid& map, const PlannerParams& params)
    : map_(map), params_(params) {
  cv::Mat free(map.height(), map.width(), CV_8UC1);
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      free.at<unsigned char>(y, x) = map.At({x, y}) == Cell::kFree ? 255 : 0;
    }
  }
  cv::Mat dist;
  cv::distanceTransform(free, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  clearance_.resize(static_cast<std::size_t>(map.width()) * static_cast<std::size_t>(map.height()));
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      clearance_[static_cast<std::size_t>(y * map.width() + x)] =
          dist.at<float>(y, x) * static_cast<float>(map.resolution());
    }
  }
  cell_cost_.resize(clearance_.size());
  for (std::size_t i = 0; i < clearance_.size(); ++i) cell_cost_[i] = CellCost(static_cast<int>(i));
}

double GridPlanner::Clearance(Vec2 p) const {
  const CellIndex c = map_.WorldToCell(p);
  if (!map_.Contains(c)) return 0.0;
  return clearance_[static_cast<std::size_t>(c.y * map_.width() + c.x)];
}

bool GridPlanner::Traversable(Vec2 p) const { return Clearance(p) > params_.robot_radius; }

// Cost multiplier of entering a cell: 1 in the open, rising to 1 + clearance_cost at the
// inflated border; infinite inside it.
double GridPlanner::CellCost(int index) const {
  const double d = clearance_[static_cast<std::size_t>(index)] - params_.robot_radius;
  if (d <= 0.0) return std::numeric_limits<double>::infinity();
  if (d >= params_.clearance) return 1.0;
  return 1.0 + params_.clearance_cost * (1.0 - d / params_.clearance);
}

bool GridPlanner::LineOfSight(Vec2 a, Vec2 b) const {
  const double len = (b - a).Norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(len / (map_.resolution() * 0.5))));
  for (int i = 0; i <= steps; ++i) {
    const Vec2 p = a + (static_cast<double>(i) / steps) * (b - a);
    if (Clearance(p) < params_.robot_radius + params_.clearance * 0.5) return false;
  }
  return true;
}

std::vector<Vec2> GridPlanner::Plan(Vec2 start, Vec2 goal) const {
  const CellIndex s = map_.WorldToCell(start), g = map_.WorldToCell(goal);
  if (!map_.Contains(s) || !map_.Contains(g) || !Traversable(goal)) return {};
  const int w = map_.width(), h = map_.height();
  const int n = w * h;
  const int si = s.y * w + s.x, gi = g.y * w + g.x;
  std::vector<double> cost(static_cast<std::size_t>(n), std::numeric_limits<double>::infinity());
  std::vector<int> parent(static_cast<std::size_t>(n), -1);
  std::vector<char> closed(static_cast<std::size_t>(n), 0);
  auto heuristic = [&](int x, int y) {
    const double dx = std::abs(x - g.x), dy = std::abs(y - g.y);
    return (std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy));
  };
  // (f, g, index): ties broken by the smaller index, so the path never depends on heap internals.
  OpenList open;
  cost[static_cast<std::size_t>(si)] = 0.0;
  open.push({heuristic(s.x, s.y), 0.0, si});
  const int dx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  const int dy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (!open.empty()) {
    const auto [f, gc, i] = open.top();
    open.pop();
    if (closed[static_cast<std::size_t>(i)]) continue;
    closed[static_cast<std::size_t>(i)] = 1;
    if (i == gi) break;
    const int x = i % w, y = i / w;
    for (int k = 0; k < 8; ++k) {
      const int nx = x + dx[k], ny = y + dy[k];
      if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
      const int j = ny * w + nx;
      if (closed[static_cast<std::size_t>(j)]) continue;
      double c = cell_cost_[static_cast<std::size_t>(j)];
      // Leaving an inflated start: allowed at a high price, never re-entering obstacles.
      if (!std::isfinite(c)) {
        if (map_.At({nx, ny}) != Cell::kFree) continue;
        if (clearance_[static_cast<std::size_t>(j)] < clearance_[static_cast<std::size_t>(i)] ||
            clearance_[static_cast<std::size_t>(i)] > params_.robot_radius) {
          continue;
        }
        c = 10.0;
      }
      const double step = (k < 4 ? 1.0 : std::sqrt(2.0)) * c;
      const double ng = gc + step;
      if (ng < cost[static_cast<std::size_t>(j)]) {
        cost[static_cast<std::size_t>(j)] = ng;
        parent[static_cast<std::size_t>(j)] = i;
        open.push({ng + heuristic(nx, ny), ng, j});
      }
    }
  }
  if (!closed[static_cast<std::size_t>(gi)]) return {};
  std::vector<Vec2> cells;
  for (int i = gi; i != -1; i = parent[static_cast<std::size_t>(i)]) {
    cells.push_back(map_.CellCenter({i % w, i / w}));
  }
  std::reverse(cells.begin(), cells.end());
  cells.front() = start;
  cells.back() = goal;
  // Shorten: from each kept point go as far along the cell path as line of sight allows.
  std::vector<Vec2> path{cells.front()};
  std::size_t at = 0;
  while (at + 1 < cells.size()) {
    std::size_t next = at + 1;
    while (next + 1 < cells.size() && LineOfSight(cells[at], cells[next + 1])) ++next;
    path.push_back(cells[next]);
    at = next;
  }
  return path;
}

}  // namespace dsloc
