// The map as a score grid for scan matching (Gaussian of the obstacle distance, free cells).
// Source: Thrun et al., Probabilistic Robotics, Sec. 6.4 (likelihood field).
#include "core/matching/score_grid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/map/distance_field.h"

namespace dsloc {

void ValidateScoreGridParams(const ScoreGridParams& p) {
  if (!std::isfinite(p.resolution) || p.resolution <= 0.0 || p.resolution > 1.0) {
    throw std::invalid_argument("score grid resolution: expected a number in (0, 1] m, got " +
                                std::to_string(p.resolution));
  }
  if (!std::isfinite(p.sigma) || p.sigma <= 0.0 || p.sigma > 5.0) {
    throw std::invalid_argument("score grid sigma: expected a number in (0, 5] m, got " +
                                std::to_string(p.sigma));
  }
}

ScoreGrid::ScoreGrid(const OccupancyGrid& map, const ScoreGridParams& p) : origin_(map.origin()) {
  ValidateScoreGridParams(p);
  const int factor = std::max(1, static_cast<int>(std::lround(p.resolution / map.resolution())));
  resolution_ = map.resolution() * factor;
  width_ = (map.width() + factor - 1) / factor;
  height_ = (map.height() + factor - 1) / factor;
  scores_.assign(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_), 0.0f);
  free_.assign(scores_.size(), 0);
  const DistanceField distance(map);
  const double cell_sigma = p.sigma / map.resolution();  // in map cells, as the distances
  for (int y = 0; y < map.height(); ++y) {
    for (int x = 0; x < map.width(); ++x) {
      const double d = distance.AtCells(x, y);
      const float s = static_cast<float>(std::exp(-0.5 * d * d / (cell_sigma * cell_sigma)));
      const std::size_t i = Index(x / factor, y / factor);
      scores_[i] = std::max(scores_[i], s);
      if (map.At({x, y}) == Cell::kFree) free_[i] = 1;
    }
  }
}

}  // namespace dsloc
