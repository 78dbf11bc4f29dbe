// A simulated laser range finder: ray casts, Gaussian noise, dropouts, LaserScan semantics.
// Source: REP-117 (+inf for no return within range_max).
#include "sim/lrf.h"

#include <algorithm>
#include <cmath>

namespace dsloc {

Lrf::Lrf(const LaserMount& mount, Rng rng) : mount_(mount), rng_(rng) {}

SimulatedScan Lrf::Scan(const PhysicsWorld& world, const Pose2& base, const b2Body* self,
                        const std::vector<PedestrianDisc>& people) {
  SimulatedScan out;
  LaserScan& s = out.scan;
  const bool full_circle = mount_.fov >= 2.0 * 3.14159265358979323846 - 1e-9;
  s.angle_min = -mount_.fov / 2.0;
  s.angle_increment =
      mount_.beams > 1 ? mount_.fov / (full_circle ? mount_.beams : mount_.beams - 1) : 0.0;
  s.range_min = mount_.range_min;
  s.range_max = mount_.range_max;
  s.ranges.resize(static_cast<std::size_t>(mount_.beams));
  const Pose2 laser = base * mount_.pose;
  ScanStats& st = out.stats;
  st.beams = mount_.beams;
  in_view_.Build(people, laser, mount_.height, mount_.range_max, s.angle_min, s.angle_increment,
                 mount_.beams);
  // The beams' directions in the laser's frame are fixed: computed once, then rotated.
  if (fan_.size() != s.ranges.size()) {
    fan_.clear();
    for (std::size_t i = 0; i < s.ranges.size(); ++i) {
      fan_.push_back({std::cos(s.BeamAngle(i)), std::sin(s.BeamAngle(i))});
    }
  }
  const double c = std::cos(laser.theta), sn = std::sin(laser.theta);
  double sum = 0.0, min_r = kNoReturn;
  for (std::size_t i = 0; i < s.ranges.size(); ++i) {
    const Vec2 dir{c * fan_[i].x - sn * fan_[i].y, sn * fan_[i].x + c * fan_[i].y};
    RayHit hit = world.RayCast(laser.Translation(), dir, mount_.range_max, mount_.height, self);
    const DiscHit person = in_view_.Nearest(static_cast<int>(i), dir);
    if (person.range < hit.range && person.range <= mount_.range_max) {
      hit = {person.range, BodyKind::kPedestrian, person.id};
    }
    // Noise and dropout draws happen for every beam so the stream stays aligned across scenes.
    const double noise = rng_.Normal(0.0, 1.0) * mount_.noise_sd;
    const bool dropped = rng_.Uniform() < mount_.dropout;
    double r = kNoReturn;
    if (std::isfinite(hit.range) && !dropped) {
      if (hit.kind == BodyKind::kPedestrian) ++st.pedestrian_hits;
      if (hit.kind == BodyKind::kRobot) ++st.robot_hits;
      r = std::max(hit.range + noise, s.range_min);
      if (r > s.range_max) r = kNoReturn;
    }
    s.ranges[i] = r;
    if (std::isfinite(r)) {
      ++st.returns;
      sum += r;
      min_r = std::min(min_r, r);
    }
  }
  st.min_range = min_r;
  st.mean_range = st.returns > 0 ? sum / st.returns : 0.0;
  return out;
}

}  // namespace dsloc
