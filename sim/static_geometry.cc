// Static geometry as exact primitives in a uniform grid: ray casts and nearest points.
// Source: Amanatides & Woo (1987); Ericson (2005), Real-Time Collision Detection, 5.1.2, 5.3.
#include "sim/static_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

namespace dsloc {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

Vec2 ClosestOnSegment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = Dot(ab, ab);
  const double t = len2 > 0.0 ? std::clamp(Dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

bool NearerObstacle(const ObstaclePoint& a, const ObstaclePoint& b) {
  return a.distance < b.distance ||
         (a.distance == b.distance &&
          (a.point.x < b.point.x || (a.point.x == b.point.x && a.point.y < b.point.y)));
}

void SortNearestFirst(std::vector<ObstaclePoint>& points) {
  for (std::size_t i = 1; i < points.size(); ++i) {
    const ObstaclePoint o = points[i];
    std::size_t j = i;
    for (; j > 0 && NearerObstacle(o, points[j - 1]); --j) points[j] = points[j - 1];
    points[j] = o;
  }
}

double StaticGeometry::BoxDistance2(const Shape& s, Vec2 p) {
  const double ex = std::max(0.0, std::max(s.lo.x - p.x, p.x - s.hi.x));
  const double ey = std::max(0.0, std::max(s.lo.y - p.y, p.y - s.hi.y));
  return ex * ex + ey * ey;
}

double StaticGeometry::Enter(int item, Vec2 o, Vec2 d) const {
  if (item < 0) {  // circle: seen only from outside
    const Shape& c = shapes_[static_cast<std::size_t>(~item)];
    const Vec2 m = c.centre - o;
    const double b = Dot(m, d), c2 = Dot(m, m) - c.radius * c.radius;
    const double disc = b * b - c2;
    if (c2 <= 0.0 || b <= 0.0 || disc < 0.0) return kInf;
    return b - std::sqrt(disc);
  }
  const Segment& s = segments_[static_cast<std::size_t>(item)];
  // A polygon's edge is entered only against its outward normal (a ray from inside sees none).
  if (Dot(d, s.outward) >= 0.0 && (s.outward.x != 0.0 || s.outward.y != 0.0)) return kInf;
  // o + t d = a + u (b - a): t = (a - o) x e / (d x e), u = (a - o) x d / (d x e).
  const Vec2 e = s.b - s.a, ao = s.a - o;
  const double den = Cross(d, e);
  if (den == 0.0) return kInf;  // parallel
  // t >= 0 and 0 <= u <= 1 tested on the numerators (signs by den's), one division at the end.
  const double nt = Cross(ao, e), nu = Cross(ao, d);
  const bool ahead =
      den > 0.0 ? nt >= 0.0 && nu >= 0.0 && nu <= den : nt <= 0.0 && nu <= 0.0 && nu >= den;
  return ahead ? nt / den : kInf;
}

double StaticGeometry::RayCast(Vec2 o, Vec2 d, double max_range, double z) const {
  if (nx_ == 0) return kInf;
  // The part of the ray inside the grid (slabs), then the cells it crosses in order.
  double t0 = 0.0, t1 = max_range;
  const double lo[2] = {origin_.x, origin_.y};
  const double hi[2] = {origin_.x + nx_ * cell_, origin_.y + ny_ * cell_};
  const double oo[2] = {o.x, o.y}, dd[2] = {d.x, d.y};
  for (int k = 0; k < 2; ++k) {
    if (dd[k] == 0.0) {
      if (oo[k] < lo[k] || oo[k] > hi[k]) return kInf;
      continue;
    }
    double ta = (lo[k] - oo[k]) / dd[k], tb = (hi[k] - oo[k]) / dd[k];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (t0 > t1) return kInf;
  const Vec2 p = o + t0 * d;
  long ix = std::clamp(static_cast<long>(std::floor((p.x - origin_.x) / cell_)), 0L, nx_ - 1);
  long iy = std::clamp(static_cast<long>(std::floor((p.y - origin_.y) / cell_)), 0L, ny_ - 1);
  const long sx = d.x > 0.0 ? 1 : -1, sy = d.y > 0.0 ? 1 : -1;
  const double dx = d.x != 0.0 ? cell_ / std::abs(d.x) : kInf;
  const double dy = d.y != 0.0 ? cell_ / std::abs(d.y) : kInf;
  double tx = d.x != 0.0 ? (origin_.x + (ix + (sx > 0 ? 1 : 0)) * cell_ - o.x) / d.x : kInf;
  double ty = d.y != 0.0 ? (origin_.y + (iy + (sy > 0 ? 1 : 0)) * cell_ - o.y) / d.y : kInf;
  double best = kInf;
  while (true) {
    const auto c = static_cast<std::size_t>(iy * nx_ + ix);
    for (std::uint32_t k = start_[c]; k < start_[c + 1]; ++k) {
      const int item = items_[k];
      const double height = item < 0 ? shapes_[static_cast<std::size_t>(~item)].height
                                     : segments_[static_cast<std::size_t>(item)].height;
      if (!(z < height)) continue;
      best = std::min(best, Enter(item, o, d));
    }
    const double exit = std::min(tx, ty);
    if (best <= exit || exit > t1) break;
    if (tx < ty) {
      ix += sx;
      tx += dx;
      if (ix < 0 || ix >= nx_) break;
    } else {
      iy += sy;
      ty += dy;
      if (iy < 0 || iy >= ny_) break;
    }
  }
  return best <= max_range ? best : kInf;
}

ObstaclePoint StaticGeometry::Nearest(const Shape& s, Vec2 p) const {
  if (s.kind == Kind::kCircle) {
    const Vec2 d = p - s.centre;
    const double n = d.Norm();
    const Vec2 dir = n > 1e-12 ? (1.0 / n) * d : Vec2{1.0, 0.0};
    return {s.centre + s.radius * dir, std::max(0.0, n - s.radius)};
  }
  // The closest point of each segment by squared distance (one square root at the end).
  Vec2 best_point = p;
  double best2 = kInf;
  bool inside = s.kind == Kind::kPolygon;
  for (int i = s.first; i < s.first + s.count; ++i) {
    const Segment& g = segments_[static_cast<std::size_t>(i)];
    const Vec2 ab = g.b - g.a, ap = p - g.a;
    const double t = g.inv_len2 > 0.0 ? std::clamp(Dot(ap, ab) * g.inv_len2, 0.0, 1.0) : 0.0;
    const Vec2 q = g.a + t * ab;
    const Vec2 pq = q - p;
    const double d2 = Dot(pq, pq);
    if (d2 < best2) {
      best2 = d2;
      best_point = q;
    }
    inside = inside && Dot(g.outward, ap) <= 0.0;
  }
  return {best_point, inside ? 0.0 : std::sqrt(best2)};
}

void StaticGeometry::ShapesNear(Vec2 p, double radius, std::vector<int>& out) const {
  out.clear();
  if (nx_ == 0) return;
  const auto cx = [&](double x) {
    return std::clamp(static_cast<long>(std::floor((x - origin_.x) / cell_)), 0L, nx_ - 1);
  };
  const auto cy = [&](double y) {
    return std::clamp(static_cast<long>(std::floor((y - origin_.y) / cell_)), 0L, ny_ - 1);
  };
  for (long y = cy(p.y - radius); y <= cy(p.y + radius); ++y) {
    for (long x = cx(p.x - radius); x <= cx(p.x + radius); ++x) {
      const auto c = static_cast<std::size_t>(y * nx_ + x);
      for (std::uint32_t k = start_[c]; k < start_[c + 1]; ++k) {
        const int item = items_[k];
        out.push_back(item < 0 ? ~item : segments_[static_cast<std::size_t>(item)].shape);
      }
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  out.erase(std::remove_if(out.begin(), out.end(),
                           [&](int id) {
                             return BoxDistance2(shapes_[static_cast<std::size_t>(id)], p) >
                                    radius * radius;
                           }),
            out.end());
}

void StaticGeometry::NearbyAmong(const std::vector<int>& shapes, Vec2 p, double radius,
                                 std::vector<ObstaclePoint>& out) const {
  out.clear();
  // One point per obstacle, the nearest over its pieces: first the piece whose box is nearest,
  // then only pieces whose boxes come nearer than that point (per-thread scratch lists).
  struct Candidate {
    double box2;
    int id, slot;  // slot: the obstacle's entry in `out`
  };
  thread_local std::vector<Candidate> within;
  thread_local std::vector<Candidate> first;  // per slot: the piece with the nearest box
  within.clear();
  first.clear();
  for (const int id : shapes) {
    const Shape& s = shapes_[static_cast<std::size_t>(id)];
    const double box2 = BoxDistance2(s, p);
    if (box2 > radius * radius) continue;
    // An obstacle's pieces have consecutive ids (PhysicsWorld adds them one element at a time)
    // and `shapes` ascends: a piece of the same obstacle as the last slot's joins it.
    int slot = -1;
    if (s.obstacle >= 0 && !first.empty() &&
        shapes_[static_cast<std::size_t>(first.back().id)].obstacle == s.obstacle) {
      slot = static_cast<int>(first.size()) - 1;
    }
    if (slot < 0) {
      slot = static_cast<int>(first.size());
      first.push_back({box2, id, slot});
    } else if (box2 < first[static_cast<std::size_t>(slot)].box2) {
      first[static_cast<std::size_t>(slot)] = {box2, id, slot};
    }
    within.push_back({box2, id, slot});
  }
  out.resize(first.size());
  for (const Candidate& c : first) {
    out[static_cast<std::size_t>(c.slot)] = Nearest(shapes_[static_cast<std::size_t>(c.id)], p);
  }
  for (const Candidate& c : within) {
    ObstaclePoint& best = out[static_cast<std::size_t>(c.slot)];
    if (c.id == first[static_cast<std::size_t>(c.slot)].id ||
        c.box2 >= best.distance * best.distance) {
      continue;
    }
    const ObstaclePoint o = Nearest(shapes_[static_cast<std::size_t>(c.id)], p);
    if (NearerObstacle(o, best)) best = o;
  }
  // Obstacles beyond the radius (their boxes were within it) are dropped.
  std::size_t kept = 0;
  for (std::size_t k = 0; k < out.size(); ++k) {
    if (out[k].distance > radius) continue;
    out[kept] = out[k];
    out[kept].obstacle = shapes_[static_cast<std::size_t>(first[k].id)].obstacle;
    ++kept;
  }
  out.resize(kept);
  SortNearestFirst(out);
}

}  // namespace dsloc
