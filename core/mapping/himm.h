// Histogramic in-motion mapping (HIMM): certainty grid from range beams, original and modified.
// Source: Borenstein & Koren, IEEE Trans. Robotics & Automation 7(4), 1991; Lee & Chung (2006)
// Sec. II-C (the modification: certainty not limited, grid thresholded after accumulation).
#pragma once

#include <vector>

#include "core/common/laser_scan.h"
#include "core/common/pose2.h"
#include "core/map/occupancy_grid.h"

namespace dsloc {

enum class HimmVariant {
  kOriginal,  // Borenstein & Koren: certainty clamped to [0, 15] at every update, GRO growth
  kModified,  // Lee & Chung: certainty not limited (a signed sum), thresholded at the end
};

struct HimmParams {
  HimmVariant variant = HimmVariant::kOriginal;
  int hit_increment = 3;   // I+ on the cell holding the beam's end point
  int miss_decrement = 1;  // I- on every cell the beam crosses before it
  int max_certainty = 15;  // original only
  // Occupied when certainty >= threshold. Original: 7 (Borenstein & Koren, the paper). Modified:
  // the paper gives no number; 3 (one net hit after all misses) is our choice.
  int threshold = 7;
  // GRO: after the increment, the hit cell becomes sum(w * C) over its 3x3 neighbourhood with w = 1
  // at the centre and 0.5 around it (original only: with unbounded certainty it would diverge).
  bool growth = true;
  // Beams without a return clear cells up to this range (0: they change nothing).
  double no_return_clear_range = 0.0;  // m
};

// The paper's two variants with their defaults.
HimmParams OriginalHimm();
HimmParams ModifiedHimm();

class Himm {
 public:
  // The certainty grid covers the same cells as an OccupancyGrid(width, height, resolution,
  // origin).
  Himm(int width, int height, double resolution, const Pose2& origin, const HimmParams& params);

  // Integrates one scan taken from `sensor_pose` (map frame, laser frame origin). Beam parts
  // outside the grid are ignored.
  void Integrate(const Pose2& sensor_pose, const LaserScan& scan);

  // Occupied: certainty >= threshold; free: a cell some beam crossed or hit and below threshold;
  // unknown: never touched.
  OccupancyGrid ToGrid() const;
  int Certainty(CellIndex c) const;
  bool Touched(CellIndex c) const;
  const HimmParams& params() const { return params_; }

 private:
  std::size_t Index(CellIndex c) const {
    return static_cast<std::size_t>(c.y) * static_cast<std::size_t>(width_) +
           static_cast<std::size_t>(c.x);
  }
  void Miss(CellIndex c);
  void Hit(CellIndex c);

  int width_, height_;
  double resolution_;
  Pose2 origin_;
  HimmParams params_;
  OccupancyGrid frame_;  // geometry only (cell lookups)
  std::vector<int> certainty_;
  std::vector<unsigned char> touched_;
};

// The cells a segment from a to b (grid-local cell units) passes through, a's cell first, b's cell
// last (Amanatides & Woo voxel traversal).
std::vector<CellIndex> TraverseCells(Vec2 a, Vec2 b);

}  // namespace dsloc
