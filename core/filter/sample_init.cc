// Particle-filter initialisation: uniform over free space (global) or Gaussian around a pose.
// Source: Thrun, Burgard & Fox, Probabilistic Robotics (2005) ch. 8.3.
#include "core/filter/sample_init.h"

#include <numbers>
#include <stdexcept>

namespace dsloc {

SampleSet InitUniformFree(const OccupancyGrid& grid, int n, Rng& rng) {
  if (n < 1) throw std::invalid_argument("InitUniformFree: n must be >= 1");
  std::vector<CellIndex> free;
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      if (grid.At({x, y}) == Cell::kFree) free.push_back({x, y});
    }
  }
  if (free.empty()) throw std::invalid_argument("InitUniformFree: the grid has no free cell");
  SampleSet out;
  out.reserve(static_cast<std::size_t>(n));
  const double res = grid.resolution();
  for (int i = 0; i < n; ++i) {
    const CellIndex c = free[rng.UniformIndex(free.size())];
    const Vec2 p = grid.LocalToWorld({(c.x + rng.Uniform()) * res, (c.y + rng.Uniform()) * res});
    const double theta = rng.Uniform(-std::numbers::pi, std::numbers::pi);
    out.push_back({{p.x, p.y, theta}, 1.0 / n});
  }
  return out;
}

SampleSet InitGaussian(const Pose2& mean, double sd_xy, double sd_theta, int n, Rng& rng) {
  if (n < 1) throw std::invalid_argument("InitGaussian: n must be >= 1");
  SampleSet out;
  out.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double x = rng.Normal(mean.x, sd_xy), y = rng.Normal(mean.y, sd_xy);
    const double theta = NormalizeAngle(rng.Normal(mean.theta, sd_theta));
    out.push_back({{x, y, theta}, 1.0 / n});
  }
  return out;
}

}  // namespace dsloc
