// Scan registration against all previous scans: a growing hit map of every registered scan, matched
// on its distance field (default) or by a coarse-to-fine RISF (optionally + ASF) pose search.
// Source: Lee & Chung (2006) Sec. II-C 1)-2) ("localization in reverse", s_t against s_1..s_t-1).
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "core/common/laser_scan.h"
#include "core/common/pose2.h"
#include "core/features/feature_map.h"
#include "core/map/occupancy_grid.h"
#include "core/mapping/certainty_tiles.h"
#include "core/mapping/reference_field.h"
#include "core/mapping/scan_match_field.h"
#include "core/raycast/ray_caster.h"
#include "core/sensor_model/similarity.h"

namespace dsloc {

struct RegistrationParams {
  // "field": correlative search + Gauss-Newton on the distance field of the reference window
  // (core/mapping/scan_match_field.h); "risf": the coarse-to-fine RISF (+ASF) pattern search below,
  // scored by ray casting into the window (the paper's "localization in reverse").
  std::string matcher = "field";
  FieldMatchParams field;
  double field_cap = 0.5;  // m, distances are capped here
  // The correlative search as a branch and bound (same result as the exhaustive search, which
  // false selects: the benchmarks' baseline).
  bool branch_and_bound = true;
  // Field matcher gating: registered when at least field_min_inliers of the end points lie within
  // inlier_distance of the reference; otherwise the prediction is kept, and the scan is added
  // when fewer than min_overlap_fraction of its end points land in observed cells ("novel"),
  // or rejected (not added: a person in front of the laser) when they land in space seen empty.
  double field_min_inliers = 0.3;
  double resolution = 0.05;  // m, reference lattice
  double window = 40.0;      // m, side of the square reference window matched against
  int rebuild_every = 1;     // scans between two rebuilds of the window
  int beam_stride = 2;       // every n-th beam is matched
  double max_range = 20.0;   // m, longer readings count as "no return" when matching
  // The reference keeps the paper's modified-HIMM certainty per lattice cell over all added
  // scans, without bounds: +hit_increment on a beam's end cell, -1 on every cell the beam
  // crossed (carve). A cell is reference once its certainty reaches reference_threshold, so a
  // person walking through space seen empty before never joins it, and one who walked by where
  // nothing was seen yet is carved away again by later beams.
  int hit_increment = 3;
  int reference_threshold = 3;
  // Free evidence is kept down to free_floor (a closed door joins the reference after three
  // hits), and beams carve only up to carve_margin before their end point, so a wall seen at a
  // grazing angle is not carved by the beams that end on it.
  int free_floor = -6;
  double carve_margin = 0.15;  // m
  bool carve = true;
  // risf matcher only: consecutive end points closer than this are joined, so that cast rays
  // cannot slip through a far wall (the field matcher reads distances and needs no joining).
  double connect_gap = 0.5;  // m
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

// Matches scans against the certainty of all scans added before. Its cost per scan is bounded by
// the window and the search, not by the number of previous scans: the certainty lives in 64 x 64
// cell tiles read tile by tile inside the window, and the window is rebuilt after every
// rebuild_every added scans or when the prediction leaves its central half.
class ScanRegistrar {
 public:
  explicit ScanRegistrar(const RegistrationParams& params);

  // Registers `scan` seen from `predicted` (sensor pose in the map frame); does not add it.
  RegistrationResult Register(const Pose2& predicted, const LaserScan& scan);
  // Adds the scan's end points seen from `pose` to the reference.
  void Add(const Pose2& pose, const LaserScan& scan);
  std::size_t reference_cells() const;  // cells at or above the threshold
  int rebuilds() const { return rebuilds_; }

 private:
  void AddCell(int x, int y);
  void Carve(Vec2 from, Vec2 to);
  void RebuildWindow(Vec2 centre);
  RegistrationResult RegisterOnField(const Pose2& predicted, const LaserScan& scan) const;
  RegistrationResult RegisterByRisf(const Pose2& predicted, const LaserScan& scan) const;
  std::vector<double> Score(const Observation& obs, const std::vector<Pose2>& poses,
                            double floor) const;

  RegistrationParams p_;
  CertaintyTiles certainty_;  // lattice cell -> certainty (signed, floored at free_floor)
  std::optional<OccupancyGrid> window_;
  std::unique_ptr<RayCaster> caster_;
  std::optional<ReferenceField> field_;
  FeatureMap features_;
  Vec2 window_centre_;
  int since_rebuild_ = 0;
  int rebuilds_ = 0;
  std::size_t added_ = 0;
};

}  // namespace dsloc
