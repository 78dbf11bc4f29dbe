// The pedestrians one scan can see, as discs: per disc the span of beams it may block, and the
// nearest disc along a beam. Source: ray-circle intersection (Ericson 2005, sec. 5.3.2).
#pragma once

#include <vector>

#include "core/common/pose2.h"

namespace dsloc {

// A moving disc seen by lasers mounted below its height.
struct PedestrianDisc {
  Vec2 centre;
  double radius;
  double height;  // m; a laser at z sees it when z < height
  int id;
};

struct DiscHit {
  double range;  // m along the beam, +inf when no disc is hit
  int id = -1;
};

class DiscsInView {
 public:
  // The discs within `max_range` of `laser` (map frame) that a laser at height z sees, with the
  // beams (angle_min + k * increment from the laser's heading, k in [0, beams)) each may cross.
  void Build(const std::vector<PedestrianDisc>& discs, const Pose2& laser, double z,
             double max_range, double angle_min, double increment, int beams);
  // The nearest disc the beam k (unit direction `dir` in the map frame) enters; a laser inside a
  // disc does not see that disc.
  DiscHit Nearest(int k, Vec2 dir) const;

 private:
  struct Candidate {
    Vec2 centre;
    double radius2;
    int first, last;  // beams that may cross it
    int id;
  };
  Vec2 origin_;
  std::vector<Candidate> candidates_;
};

}  // namespace dsloc
