// The crowd's motion over one tick: integration, then contact projection.
// Source: semi-implicit Euler; Jakobsen (2001) for the contact projection (sim/walker_contacts.h).
#include <algorithm>
#include <cmath>

#include "sim/crowd.h"
#include "sim/walker_contacts.h"

namespace dsloc {

void Crowd::Integrate(double dt) {
  const SocialForceParams& p = spec_.params;
  for (const std::size_t i : active_) {
    Walker& w = walkers_[i];
    // v += a dt, capped at factor x the desired speed; x += v dt (semi-implicit Euler).
    Vec2 v = w.velocity + dt * accel_[i];
    const double vmax = p.max_speed_factor * w.speed;
    const double speed = v.Norm();
    if (speed > vmax) v = (vmax / speed) * v;
    w.velocity = v;
    w.position = w.position + dt * v;
    if (speed > 0.05 && !w.standing) w.facing = v;
  }
}

void Crowd::ResolveContacts(const PhysicsWorld& world, const CrowdRobot& robot) {
  // Walkers among themselves: a few Gauss-Seidel passes (in double-loop order) until none
  // overlaps; then walls and the robot, which are never pushed back. Only pairs within a
  // margin of touching take part: the passes move a walker by parts of overlaps, centimetres.
  constexpr double kMargin = 0.1;
  touching_.clear();
  for (const auto& [i, j] : close_pairs_) {
    if (WithinOfTouching(i, j, kMargin)) touching_.emplace_back(i, j);
  }
  constexpr int kPasses = 4;
  for (int pass = 0; pass < kPasses && !touching_.empty(); ++pass) {
    bool any = false;
    for (const auto& [i, j] : touching_) {
      Walker& a = walkers_[i];
      Walker& b = walkers_[j];
      WalkerDisc da{a.position, a.velocity, a.radius};
      WalkerDisc db{b.position, b.velocity, b.radius};
      if (!SeparateWalkers(da, db)) continue;
      any = true;
      a.position = da.position;
      a.velocity = da.velocity;
      b.position = db.position;
      b.velocity = db.velocity;
    }
    if (!any) break;
  }
  robot_fixtures_.clear();
  Vec2 robot_velocity{};
  Vec2 robot_lo{1e300, 1e300}, robot_hi{-1e300, -1e300};  // the robot's bounding box
  if (robot.body != nullptr) {
    for (const b2Fixture* f = robot.body->GetFixtureList(); f; f = f->GetNext()) {
      robot_fixtures_.push_back(f);
      const b2AABB& box = f->GetAABB(0);
      robot_lo = {std::min<double>(robot_lo.x, box.lowerBound.x),
                  std::min<double>(robot_lo.y, box.lowerBound.y)};
      robot_hi = {std::max<double>(robot_hi.x, box.upperBound.x),
                  std::max<double>(robot_hi.y, box.upperBound.y)};
    }
    const b2Vec2 v = robot.body->GetLinearVelocity();
    robot_velocity = {v.x, v.y};
  }
  constexpr int kPushes = 3;  // after a push the nearest points are found again
  for (std::size_t a = 0; a < active_.size(); ++a) {
    Walker& w = walkers_[active_[a]];
    WalkerDisc d{w.position, w.velocity, w.radius};
    // The distance to static geometry changes no faster than the walker moves.
    w.static_gap -= (w.position - start_positions_[a]).Norm();
    for (int k = 0; k < kPushes && w.static_gap < d.radius; ++k) {
      LookAround(world, w, d.position);
      if (obstacles_.empty() || !PushOutOfObstacle(d, obstacles_.front(), {})) break;
      w.static_gap = 0.0;  // touching after the push; looked up again
    }
    const Vec2 before_robot = d.position;
    const bool near_robot =
        d.position.x + d.radius >= robot_lo.x && d.position.x - d.radius <= robot_hi.x &&
        d.position.y + d.radius >= robot_lo.y && d.position.y - d.radius <= robot_hi.y;
    for (int k = 0; k < kPushes && near_robot; ++k) {
      PhysicsWorld::NearbyAmong(robot_fixtures_, d.position, d.radius, obstacles_);
      if (obstacles_.empty() || !PushOutOfObstacle(d, obstacles_.front(), robot_velocity)) break;
    }
    w.static_gap -= (d.position - before_robot).Norm();
    w.position = d.position;
    w.velocity = d.velocity;
  }
}

}  // namespace dsloc
