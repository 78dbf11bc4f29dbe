// CPU-side vertex lists for one draw call each.
// Source: OpenGL interleaved vertex arrays.
#include "sim/render/vertex_batch.h"

#include <cmath>
#include <numbers>

namespace dsloc {

void VertexBatch::Triangle(Vec2 a, Vec2 b, Vec2 c, Rgba color) {
  Add(a, color);
  Add(b, color);
  Add(c, color);
}

void VertexBatch::Quad(Vec2 a, Vec2 b, Vec2 c, Vec2 d, Rgba color) {
  Triangle(a, b, c, color);
  Triangle(a, c, d, color);
}

void VertexBatch::Disc(Vec2 centre, double radius, Rgba color, int sides) {
  Vec2 prev = centre + Vec2{radius, 0.0};
  for (int i = 1; i <= sides; ++i) {
    const double a = 2.0 * std::numbers::pi * i / sides;
    const Vec2 next = centre + radius * Vec2{std::cos(a), std::sin(a)};
    Triangle(centre, prev, next, color);
    prev = next;
  }
}

void VertexBatch::Ring(Vec2 centre, double radius, double width, Rgba color, int sides) {
  const double r0 = radius - 0.5 * width, r1 = radius + 0.5 * width;
  for (int i = 0; i < sides; ++i) {
    const double a0 = 2.0 * std::numbers::pi * i / sides;
    const double a1 = 2.0 * std::numbers::pi * (i + 1) / sides;
    const Vec2 u0{std::cos(a0), std::sin(a0)}, u1{std::cos(a1), std::sin(a1)};
    Quad(centre + r0 * u0, centre + r1 * u0, centre + r1 * u1, centre + r0 * u1, color);
  }
}

void VertexBatch::Square(Vec2 c, double h, Rgba color) {
  Quad(c + Vec2{-h, -h}, c + Vec2{h, -h}, c + Vec2{h, h}, c + Vec2{-h, h}, color);
}

void VertexBatch::ThickSegment(Vec2 a, Vec2 b, double width, Rgba color) {
  const Vec2 d = b - a;
  const double len = d.Norm();
  if (len <= 0.0) return;
  const Vec2 n = (0.5 * width / len) * Vec2{-d.y, d.x};
  Quad(a + n, b + n, b - n, a - n, color);
}

void VertexBatch::ThickPolyline(const std::vector<Vec2>& pts, double width, Rgba color) {
  for (std::size_t i = 1; i < pts.size(); ++i) ThickSegment(pts[i - 1], pts[i], width, color);
}

void VertexBatch::Arrow(const Pose2& pose, double length, double width, Rgba color) {
  Triangle(pose * Vec2{0.5 * length, 0.0}, pose * Vec2{-0.5 * length, 0.5 * width},
           pose * Vec2{-0.5 * length, -0.5 * width}, color);
}

}  // namespace dsloc
