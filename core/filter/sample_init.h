// Particle-filter initialisation: uniform over free space (global) or Gaussian around a pose.
// Source: Lee & Chung (2006) Sec. IV-B (1000 samples spread uniformly); Thrun et al., PR ch. 8.
#pragma once

#include "core/filter/sample_set.h"
#include "core/map/occupancy_grid.h"

namespace dsloc {

// n samples, positions uniform over the free cells' area, headings uniform in [-pi, pi),
// weights 1/n. Throws std::invalid_argument if the grid has no free cell or n < 1.
SampleSet InitUniformFree(const OccupancyGrid& grid, int n, Rng& rng);

// n samples with x, y ~ N(mean, sd_xy^2) and theta ~ N(mean.theta, sd_theta^2), weights 1/n.
SampleSet InitGaussian(const Pose2& mean, double sd_xy, double sd_theta, int n, Rng& rng);

}  // namespace dsloc
