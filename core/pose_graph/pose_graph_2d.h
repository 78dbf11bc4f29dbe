// A 2D pose graph: robot poses joined by measured relative poses, solved by least squares.
// Source: Grisetti, Kuemmerle, Stachniss & Burgard (2010), "A tutorial on graph-based SLAM".
#pragma once

#include <string>
#include <vector>

#include "core/common/pose2.h"

namespace dsloc {

// "Pose `to` seen from pose `from` is `relative`", with independent Gaussian errors of
// sigma_xy (m, each axis of `from`'s frame) and sigma_theta (rad). A robust constraint (a loop
// closure that may be wrong) has a Cauchy loss: beyond robust_scale sigmas it pulls less and less.
struct PoseConstraint {
  int from = 0;
  int to = 0;
  Pose2 relative;
  double sigma_xy = 0.05;
  double sigma_theta = 0.01;
  bool robust = false;
};

struct PoseGraphOptions {
  int max_iterations = 100;
  double robust_scale = 1.0;  // in sigmas, of the Cauchy loss of robust constraints
};

struct PoseGraphSummary {
  int iterations = 0;
  double initial_cost = 0.0;  // half the sum of squared whitened residuals
  double final_cost = 0.0;
  bool usable = false;  // Ceres reported a usable solution
  std::string report;   // Ceres' one-line summary
};

// Throws std::invalid_argument when a constraint names a pose outside `initial`, joins a pose to
// itself, or has a non-positive or non-finite sigma. The first pose stays fixed (the map frame).
// Deterministic: one thread, sparse Cholesky.
std::vector<Pose2> OptimizePoseGraph(const std::vector<Pose2>& initial,
                                     const std::vector<PoseConstraint>& constraints,
                                     const PoseGraphOptions& options,
                                     PoseGraphSummary* summary = nullptr);

}  // namespace dsloc
