// The pluggable sensor model p(o|s,m) of eq. (1): one observation scored against many samples.
// Source: Lee & Chung (2006) Sec. II-A/B (RISF, ASF) plus the baselines they argue against.
#pragma once

#include <memory>
#include <string_view>
#include <vector>

#include "core/common/laser_scan.h"
#include "core/features/feature_map.h"
#include "core/features/scan_lines.h"
#include "core/map/occupancy_grid.h"
#include "core/raycast/ray_caster.h"

namespace dsloc {

// One scan prepared once per update (its beam fan and its Hough line features).
struct Observation {
  LaserScan scan;
  BeamFan fan;
  std::vector<ScanLine> lines;  // scanHT, only those passing eq. (5)-(6)
};

Observation MakeObservation(const LaserScan& scan, const HoughParams& hough = {});

// Scores are unnormalised likelihoods (>= 0, larger = more similar); eta of eq. (1) is applied by
// the filter. Score() takes sensor poses (sample pose composed with the laser mount).
class Similarity {
 public:
  virtual ~Similarity() = default;
  virtual std::string_view name() const = 0;
  virtual std::vector<double> Score(const Observation& obs,
                                    const std::vector<Pose2>& sensor_poses) const = 0;
};

// Everything a similarity may read; must outlive the similarity built from it.
struct MapContext {
  const OccupancyGrid& grid;
  const RayCaster& caster;
  const FeatureMap* features = nullptr;  // needed by "asf" and "risf+asf"
};

struct RisfParams {
  // Floor of |scanDist - refDist'| in eq. (3) (the paper's "small value"): differences below the
  // laser's noise are not told apart, so each beam adds at most 1 / floor.
  double floor = 0.05;  // m
};

struct AsfParams {
  double floor = 1e-3;  // smallest denominator of eq. (4)
  // A scan line with no visible map line (or a worse match) counts this squared difference.
  double max_squared_difference = 1.0;
};

struct BeamProductParams {  // Thrun et al. PR Table 6.1 mixture, multiplied over beams
  double sigma_hit = 0.1;   // m
  double z_hit = 0.99, z_rand = 0.01, z_max = 0.0;
  // p_short (unexpected obstacles): z_short * eta * lambda_short exp(-lambda_short z) for z below
  // the reference, eta = 1 / (1 - exp(-lambda_short ref)). 0 keeps the model without it; ROS amcl
  // beam defaults are z_hit 0.95, z_short 0.1, z_max 0.05, z_rand 0.05, sigma 0.2, lambda 0.1.
  double z_short = 0.0, lambda_short = 0.1;  // -, 1/m
};

struct LikelihoodFieldParams {  // nav2_amcl likelihood_field defaults
  double sigma_hit = 0.2;       // m
  double z_hit = 0.5, z_rand = 0.5;
  double max_distance = 2.0;  // m, distance-field cap
};

// The paper's models: RISF, ASF and their weighted sum (what the localizer builds).
struct SimilarityParams {
  RisfParams risf;
  AsfParams asf;
  double risf_weight = 1.0;  // P9 of the paper: RISF + ASF with weights 1 and 1
  double asf_weight = 1.0;
};

// The baselines the paper argues against (benchmarks and comparisons only).
struct BaselineSimilarityParams {
  BeamProductParams beam;
  LikelihoodFieldParams field;
};

// Names: "risf", "asf", "risf+asf", "beam_product", "likelihood_field".
// Throws std::invalid_argument for another name or an "asf" variant without a feature map.
std::unique_ptr<Similarity> MakeSimilarity(std::string_view name, const MapContext& ctx,
                                           const SimilarityParams& params = {},
                                           const BaselineSimilarityParams& baselines = {});

}  // namespace dsloc
