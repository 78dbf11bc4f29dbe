// Contact projection for walker discs.
// Source: Jakobsen (2001), "Advanced Character Physics"; Müller et al. (2007), sec. 3.3.
#include "sim/walker_contacts.h"

#include <cmath>

namespace dsloc {
namespace {

constexpr double kSlop = 1e-6;  // m of overlap left alone: a resolved contact touches to rounding

}  // namespace

bool SeparateWalkers(WalkerDisc& a, WalkerDisc& b) {
  const Vec2 d = b.position - a.position;
  const double reach = a.radius + b.radius;
  const double dist2 = Dot(d, d);
  if (dist2 >= reach * reach) return false;
  const double dist = std::sqrt(dist2);
  if (reach - dist < kSlop) return false;  // touching, up to rounding
  // Coincident centres: part them along x (any fixed axis keeps the run deterministic).
  const Vec2 n = dist > 1e-12 ? (1.0 / dist) * d : Vec2{1.0, 0.0};
  const double half = 0.5 * (reach - dist);
  a.position = a.position - half * n;
  b.position = b.position + half * n;
  const double closing = Dot(a.velocity - b.velocity, n);  // > 0: they approach
  if (closing > 0.0) {
    a.velocity = a.velocity - (0.5 * closing) * n;
    b.velocity = b.velocity + (0.5 * closing) * n;
  }
  return true;
}

bool PushOutOfObstacle(WalkerDisc& w, const ObstaclePoint& o, Vec2 obstacle_velocity) {
  if (o.distance >= w.radius - kSlop) return false;
  Vec2 n;
  double move = 0.0;
  if (o.distance > 0.0) {
    n = (1.0 / o.distance) * (w.position - o.point);
    move = w.radius - o.distance;
  } else {
    // The centre is inside: leave through the nearest point of the outline.
    const Vec2 out = o.point - w.position;
    const double len = out.Norm();
    if (len < 1e-12) return false;
    n = (1.0 / len) * out;
    move = len + w.radius;
  }
  w.position = w.position + move * n;
  const double into = Dot(w.velocity - obstacle_velocity, n);  // < 0: moving into it
  if (into < 0.0) w.velocity = w.velocity - into * n;
  return true;
}

}  // namespace dsloc
