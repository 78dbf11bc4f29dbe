// Scan registration against all previous scans: a growing hit map of every registered scan and a
// coarse-to-fine RISF (optionally + ASF) pose search around the odometry prediction.
// Source: Lee & Chung (2006) Sec. II-C 1)-2) ("localization in reverse", s_t against s_1..s_t-1).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "core/feature_map.h"
#include "core/laser_scan.h"
#include "core/occupancy_grid.h"
#include "core/pose2.h"
#include "core/ray_caster.h"
#include "core/similarity.h"

namespace dsloc {

struct RegistrationParams {
  double resolution = 0.05;  // m, reference lattice
  double window = 40.0;      // m, side of the square reference window cast against
  int rebuild_every = 5;     // scans between two rebuilds of the window
  int beam_stride = 2;       // every n-th beam is matched
  double max_range = 20.0;   // m, longer readings count as "no return" when matching
  int min_hits = 1;          // reference cell occupied after this many end points
  double connect_gap = 0.5;  // m, consecutive end points closer than this are joined
  int dedup_radius = 0;      // cells; see ScanRegistrar::Add
  bool use_asf = false;      // "risf+asf" when the scan and the window have lines
  // Matching score (MakeSimilarity name): "risf" (eq. (3); + ASF eq. (4) with use_asf) or a
  // baseline such as "likelihood_field".
  std::string similarity = "risf";
  std::string caster = "exact";      // MakeRayCaster name
  double initial_step_xy = 0.16;     // m, coarsest search step (halved at every level)
  double initial_step_theta = 0.07;  // rad
  int levels = 6;
  int max_iterations = 10;  // moves of the 3x3x3 pattern per level
  // The search stays within this distance of the odometry prediction: a scan that sees mostly
  // new space would otherwise slide along to wherever a few of its beams line up.
  double max_correction_xy = 0.25;     // m
  double max_correction_theta = 0.12;  // rad
  double min_floor = 0.02;             // m, RISF floor of eq. (3) at the finest levels
  double floor_per_step = 0.5;         // RISF floor = max(min_floor, floor_per_step * step)
  // After the search: a scan whose matched beams mostly see no reference (overlap below
  // min_overlap_fraction) keeps the prediction and is added ("novel"); otherwise it is
  // registered when at least min_inlier_fraction of its overlapping beams lie within
  // inlier_distance of the reference, and rejected (prediction kept, scan not added) if not.
  double min_overlap_fraction = 0.3;
  double min_inlier_fraction = 0.5;
  double inlier_distance = 0.15;  // m
};

struct RegistrationResult {
  Pose2 pose;               // registered (or predicted) sensor pose
  bool registered = false;  // the search result was accepted
  bool novel = false;       // too little overlap to register: prediction kept, scan added
  double overlap_fraction = 0.0;
  double inlier_fraction = 0.0;
  int candidates = 0;  // poses scored
};

// Matches scans against the union of all scans added before (its cost per scan is bounded by
// the window size and the search pattern, not by the number of previous scans: the hit store is
// an ordered map queried row by row inside the window, and the window is rebuilt every
// rebuild_every scans or when the prediction leaves its central half).
class ScanRegistrar {
 public:
  explicit ScanRegistrar(const RegistrationParams& params);

  // Registers `scan` seen from `predicted` (sensor pose in the map frame); does not add it.
  RegistrationResult Register(const Pose2& predicted, const LaserScan& scan);
  // Adds the scan's end points seen from `pose` to the reference.
  void Add(const Pose2& pose, const LaserScan& scan);
  std::size_t reference_cells() const { return hits_.size(); }
  int rebuilds() const { return rebuilds_; }

 private:
  void AddCell(int x, int y);
  void RebuildWindow(Vec2 centre);
  std::vector<double> Score(const Observation& obs, const std::vector<Pose2>& poses,
                            double floor) const;

  RegistrationParams p_;
  std::map<std::int64_t, int> hits_;  // lattice cell key -> end points
  std::optional<OccupancyGrid> window_;
  std::unique_ptr<RayCaster> caster_;
  FeatureMap features_;
  Vec2 window_centre_;
  int since_rebuild_ = 0;
  int rebuilds_ = 0;
  std::size_t added_ = 0;
};

}  // namespace dsloc
