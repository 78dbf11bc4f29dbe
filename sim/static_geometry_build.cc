// Building the static geometry: primitives from Box2D's fixtures, then the grid over them.
// Source: sim/static_geometry.h; the grid is a compressed row of cells (counting sort).
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/static_geometry.h"

namespace dsloc {
namespace {

Vec2 V(b2Vec2 v) { return {v.x, v.y}; }

}  // namespace

void StaticGeometry::AddFixture(const b2Shape& shape, Tag tag) {
  const int id = static_cast<int>(shapes_.size());
  Shape s{Kind::kEdges,
          static_cast<int>(segments_.size()),
          0,
          {},
          0.0,
          tag.height,
          tag.obstacle,
          {},
          {}};
  auto add = [&](Vec2 a, Vec2 b, Vec2 outward) {
    const double len2 = Dot(b - a, b - a);
    segments_.push_back({a, b, outward, len2 > 0.0 ? 1.0 / len2 : 0.0, tag.height, id});
    ++s.count;
  };
  std::vector<Vec2> points;
  switch (shape.GetType()) {
    case b2Shape::e_polygon: {
      const auto& poly = static_cast<const b2PolygonShape&>(shape);
      s.kind = Kind::kPolygon;
      for (int i = 0; i < poly.m_count; ++i) points.push_back(V(poly.m_vertices[i]));
      for (std::size_t i = 0; i < points.size(); ++i) {
        const Vec2 a = points[i], b = points[(i + 1) % points.size()];
        const Vec2 e = b - a;
        const double len = e.Norm();
        // Box2D keeps polygon vertices counter-clockwise: the outside is to the right.
        add(a, b, len > 0.0 ? Vec2{e.y / len, -e.x / len} : Vec2{});
      }
      break;
    }
    case b2Shape::e_circle: {
      const auto& c = static_cast<const b2CircleShape&>(shape);
      s.kind = Kind::kCircle;
      s.centre = V(c.m_p);
      s.radius = c.m_radius;
      points = {s.centre - Vec2{s.radius, s.radius}, s.centre + Vec2{s.radius, s.radius}};
      break;
    }
    case b2Shape::e_edge: {
      const auto& e = static_cast<const b2EdgeShape&>(shape);
      points = {V(e.m_vertex1), V(e.m_vertex2)};
      add(points[0], points[1], {});
      break;
    }
    case b2Shape::e_chain: {
      const auto& c = static_cast<const b2ChainShape&>(shape);
      for (int i = 0; i < c.m_count; ++i) points.push_back(V(c.m_vertices[i]));
      for (std::size_t i = 0; i + 1 < points.size(); ++i) add(points[i], points[i + 1], {});
      break;
    }
    default:
      return;
  }
  if (points.empty()) return;
  for (const Vec2 q : points) {
    if (!std::isfinite(q.x) || !std::isfinite(q.y)) {
      throw std::invalid_argument("a static shape with a non-finite coordinate");
    }
  }
  s.lo = s.hi = points.front();
  for (const Vec2 q : points) {
    s.lo = {std::min(s.lo.x, q.x), std::min(s.lo.y, q.y)};
    s.hi = {std::max(s.hi.x, q.x), std::max(s.hi.y, q.y)};
  }
  shapes_.push_back(s);
}

void StaticGeometry::BuildGrid() {
  if (shapes_.empty()) return;
  Vec2 lo = shapes_.front().lo, hi = shapes_.front().hi;
  for (const Shape& s : shapes_) {
    lo = {std::min(lo.x, s.lo.x), std::min(lo.y, s.lo.y)};
    hi = {std::max(hi.x, s.hi.x), std::max(hi.y, s.hi.y)};
  }
  cell_ = std::max(1.0, std::max(hi.x - lo.x, hi.y - lo.y) / (kMaxCellsPerAxis - 1));
  origin_ = lo;
  nx_ = static_cast<long>((hi.x - lo.x) / cell_) + 1;
  ny_ = static_cast<long>((hi.y - lo.y) / cell_) + 1;
  // Each item in every cell its bounding box touches: counted, then filled (CSR).
  struct Span {
    int item;
    long x0, y0, x1, y1;
  };
  std::vector<Span> spans;
  const auto span = [&](int item, Vec2 a, Vec2 b) {
    const auto cx = [&](double x) {
      return std::clamp(static_cast<long>((x - origin_.x) / cell_), 0L, nx_ - 1);
    };
    const auto cy = [&](double y) {
      return std::clamp(static_cast<long>((y - origin_.y) / cell_), 0L, ny_ - 1);
    };
    spans.push_back({item, cx(std::min(a.x, b.x)), cy(std::min(a.y, b.y)), cx(std::max(a.x, b.x)),
                     cy(std::max(a.y, b.y))});
  };
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    span(static_cast<int>(i), segments_[i].a, segments_[i].b);
  }
  for (std::size_t i = 0; i < shapes_.size(); ++i) {
    if (shapes_[i].kind == Kind::kCircle) span(~static_cast<int>(i), shapes_[i].lo, shapes_[i].hi);
  }
  double entries = 0.0;
  for (const Span& sp : spans) {
    entries += static_cast<double>(sp.x1 - sp.x0 + 1) * static_cast<double>(sp.y1 - sp.y0 + 1);
  }
  if (entries > kMaxEntries) {
    throw std::invalid_argument(
        "the static geometry would fill " + std::to_string(static_cast<long long>(entries)) +
        " grid entries for laser casts (at most " +
        std::to_string(static_cast<long long>(kMaxEntries)) +
        "): long slanted walls or polygons across a large world; split them or make the world "
        "smaller");
  }
  start_.assign(static_cast<std::size_t>(nx_ * ny_) + 1, 0);
  for (const Span& s : spans) {
    for (long y = s.y0; y <= s.y1; ++y) {
      for (long x = s.x0; x <= s.x1; ++x) ++start_[static_cast<std::size_t>(y * nx_ + x) + 1];
    }
  }
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  items_.resize(start_.back());
  std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
  for (const Span& s : spans) {
    for (long y = s.y0; y <= s.y1; ++y) {
      for (long x = s.x0; x <= s.x1; ++x)
        items_[fill[static_cast<std::size_t>(y * nx_ + x)]++] = s.item;
    }
  }
}

}  // namespace dsloc
