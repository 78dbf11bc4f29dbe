// Path tracking: pure pursuit (differential) and pursuit velocity (holonomic).
// Source: Coulter (1992), curvature = 2 sin(alpha) / L.
#include "core/planning/path_follower.h"

#include <algorithm>
#include <cmath>

namespace dsloc {
namespace {

// The point `lookahead` metres along the path beyond the point of the path closest to p.
Vec2 LookaheadPoint(const std::vector<Vec2>& path, Vec2 p, double lookahead) {
  std::size_t best_seg = 0;
  double best_t = 0.0, best_d = 1e300;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Vec2 ab = path[i + 1] - path[i];
    const double len2 = Dot(ab, ab);
    const double t = len2 > 0 ? std::clamp(Dot(p - path[i], ab) / len2, 0.0, 1.0) : 0.0;
    const double d = (path[i] + t * ab - p).Norm();
    if (d < best_d) {
      best_d = d;
      best_seg = i;
      best_t = t;
    }
  }
  double remaining = lookahead;
  Vec2 at = path[best_seg] + best_t * (path[best_seg + 1] - path[best_seg]);
  for (std::size_t i = best_seg; i + 1 < path.size(); ++i) {
    const Vec2 end = path[i + 1];
    const double seg = (end - at).Norm();
    if (seg >= remaining) return at + (remaining / seg) * (end - at);
    remaining -= seg;
    at = end;
  }
  return path.back();
}

}  // namespace

FollowCommand FollowPath(const std::vector<Vec2>& path, const Pose2& pose,
                         const FollowerParams& p) {
  if (path.empty()) return {{}, true};
  const Vec2 goal = path.back();
  const double to_goal = (goal - pose.Translation()).Norm();
  if (to_goal < p.goal_tolerance) return {{}, true};
  const Vec2 target =
      path.size() == 1 ? goal : LookaheadPoint(path, pose.Translation(), p.lookahead);
  const Vec2 local = pose.Inverse() * target;  // in the robot frame
  const double dist = std::max(local.Norm(), 1e-6);
  const double alpha = std::atan2(local.y, local.x);
  const double speed = p.max_speed * std::clamp(to_goal / p.slow_distance, 0.2, 1.0);
  Twist t;
  if (p.holonomic) {
    t.vx = speed * local.x / dist;
    t.vy = speed * local.y / dist;
    t.w = std::clamp(1.5 * alpha, -p.max_turn, p.max_turn);  // face the direction of travel
  } else if (std::abs(alpha) > p.turn_in_place) {
    t.w = std::clamp(1.5 * alpha, -p.max_turn, p.max_turn);
  } else {
    t.vx = speed;
    t.w = std::clamp(2.0 * speed * std::sin(alpha) / dist, -p.max_turn, p.max_turn);
  }
  return {t, false};
}

}  // namespace dsloc
