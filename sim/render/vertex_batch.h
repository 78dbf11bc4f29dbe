// CPU-side vertex lists (2D position + RGBA) for one draw call each: triangles or lines.
// Source: OpenGL interleaved vertex arrays (glVertexPointer/glColorPointer layout).
#pragma once

#include <cstdint>
#include <vector>

#include "core/common/pose2.h"

namespace dsloc {

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  friend bool operator==(Rgba, Rgba) = default;
};

struct Vertex {
  float x, y;
  Rgba color;
};
static_assert(sizeof(Vertex) == 12);

class VertexBatch {
 public:
  void Clear() { v_.clear(); }
  void Reserve(std::size_t n) { v_.reserve(n); }
  const std::vector<Vertex>& vertices() const { return v_; }
  bool empty() const { return v_.empty(); }

  void Add(Vec2 p, Rgba c) { v_.push_back({static_cast<float>(p.x), static_cast<float>(p.y), c}); }
  // Triangles.
  void Triangle(Vec2 a, Vec2 b, Vec2 c, Rgba color);
  void Quad(Vec2 a, Vec2 b, Vec2 c, Vec2 d, Rgba color);  // a-b-c-d in order around
  void Disc(Vec2 centre, double radius, Rgba color, int sides = 24);
  void Ring(Vec2 centre, double radius, double width, Rgba color, int sides = 32);
  void Square(Vec2 centre, double half, Rgba color);
  // A thick segment as a quad (`width` in world units).
  void ThickSegment(Vec2 a, Vec2 b, double width, Rgba color);
  void ThickPolyline(const std::vector<Vec2>& pts, double width, Rgba color);
  // An arrow-head triangle at `pose` pointing along its heading.
  void Arrow(const Pose2& pose, double length, double width, Rgba color);
  // Lines (pairs of vertices).
  void Segment(Vec2 a, Vec2 b, Rgba color) {
    Add(a, color);
    Add(b, color);
  }

 private:
  std::vector<Vertex> v_;
};

}  // namespace dsloc
