// Loads a WorldDescription from YAML with strict validation.
// Source: dsloc world schema (sim/README.md).
#include "sim/world_yaml.h"

#include <cmath>
#include <filesystem>
#include <numbers>

#include "sim/trace_format.h"

namespace dsloc {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Wall ReadWall(YamlMap m) {
  Wall w;
  w.from = m.Point("from");
  w.to = m.Point("to");
  const double length = (w.to - w.from).Norm();
  if (!(length > 0.0)) m.Fail("to", "a point different from 'from'");
  w.thickness = m.NumberOr("thickness", 0.2, Range::Positive());
  w.height = m.NumberOr("height", 2.5, Range::Positive());
  for (YamlMap d : m.MapList("doors")) {
    Door door;
    door.width = d.NumberOr("width", 0.9, Range::Positive());
    if (!(door.width < length)) {
      d.Fail("width", "a door narrower than its wall (" + FormatFixed(length, 2) + " m long)");
    }
    door.at = d.Number("at", Range::Between(door.width / 2.0, length - door.width / 2.0));
    door.open = d.BoolOr("open", true);
    for (const Door& other : w.doors) {
      if (std::abs(other.at - door.at) < (other.width + door.width) / 2.0) {
        d.Fail("at", "a door that does not overlap the wall's door at " + FormatFixed(other.at, 2) +
                         " m (width " + FormatFixed(other.width, 2) + " m)");
      }
    }
    d.Finish();
    w.doors.push_back(door);
  }
  m.Finish();
  return w;
}

Box ReadBox(YamlMap m) {
  Box b;
  b.center = m.Point("center");
  b.size = m.Point("size", Range{0.0, 2.0 * kMaxCoordinate, true});
  b.angle = m.NumberOr("angle_deg", 0.0, Range::Between(-360, 360)) * kDeg;
  b.height = m.NumberOr("height", 1.0, Range::Positive());
  m.Finish();
  return b;
}

Circle ReadCircle(YamlMap m) {
  Circle c;
  c.center = m.Point("center");
  c.radius = m.Number("radius", Range{0.0, kMaxCoordinate, true});
  c.height = m.NumberOr("height", 2.0, Range::Positive());
  m.Finish();
  return c;
}

Polygon ReadPolygon(YamlMap m) {
  Polygon p;
  p.vertices = m.Points("vertices", 3);
  if (p.vertices.size() > 8) m.Fail("vertices", "at most 8 vertices");
  for (std::size_t i = 0; i < p.vertices.size(); ++i) {
    const Vec2 a = p.vertices[i], b = p.vertices[(i + 1) % p.vertices.size()];
    const Vec2 c = p.vertices[(i + 2) % p.vertices.size()];
    if (!(Cross(b - a, c - b) > 0.0)) m.Fail("vertices", "a counter-clockwise convex polygon");
  }
  p.height = m.NumberOr("height", 1.0, Range::Positive());
  m.Finish();
  return p;
}

CurvedWall ReadArc(YamlMap m) {
  CurvedWall a;
  a.center = m.Point("center");
  a.radius = m.Number("radius", Range{0.0, kMaxCoordinate, true});
  a.from = m.Number("from_deg", Range::Between(-720, 720)) * kDeg;
  a.to = m.Number("to_deg", Range::Between(-720, 720)) * kDeg;
  if (!(a.to > a.from)) m.Fail("to_deg", "a value > from_deg");
  a.thickness = m.NumberOr("thickness", 0.1, Range::Positive());
  a.height = m.NumberOr("height", 1.5, Range::Positive());
  m.Finish();
  return a;
}

}  // namespace

WorldDescription LoadWorld(const std::string& path) {
  YamlMap m = YamlMap::LoadFile(path);
  WorldDescription w;
  w.name = m.String("name");
  // `boundary`: a closed polygon of outer walls, a shorthand for consecutive walls.
  if (m.Has("boundary")) {
    const auto pts = m.Points("boundary", 3);
    const double t = m.NumberOr("boundary_thickness", 0.2, Range::Positive());
    for (std::size_t i = 0; i < pts.size(); ++i) {
      const Vec2 a = pts[i], b = pts[(i + 1) % pts.size()];
      if (!((b - a).Norm() > 0.0)) {
        m.Fail("boundary", "a polygon without repeated consecutive points (point " +
                               std::to_string(i) + " repeats the next)");
      }
      w.walls.push_back({a, b, t, 2.5, {}});
    }
  } else {
    m.NumberOr("boundary_thickness", 0.2, Range::Positive());
  }
  for (YamlMap x : m.MapList("walls")) w.walls.push_back(ReadWall(x));
  for (YamlMap x : m.MapList("boxes")) w.boxes.push_back(ReadBox(x));
  for (YamlMap x : m.MapList("circles")) w.circles.push_back(ReadCircle(x));
  for (YamlMap x : m.MapList("polygons")) w.polygons.push_back(ReadPolygon(x));
  for (YamlMap x : m.MapList("arcs")) w.arcs.push_back(ReadArc(x));
  if (m.Has("bitmap")) {
    YamlMap b = m.Map("bitmap");
    w.bitmap_yaml = ResolveBeside(path, b.String("map"));
    std::error_code ec;
    if (!std::filesystem::is_regular_file(w.bitmap_yaml, ec)) {
      b.Fail("map", "an existing map_server YAML file (" + w.bitmap_yaml +
                        ": cannot open file, no such file)");
    }
    w.bitmap_height = b.NumberOr("height", 2.5, Range::Positive());
    b.Finish();
  }
  m.Finish();
  if (w.walls.empty() && w.bitmap_yaml.empty()) {
    throw InputError(path + ": a world needs walls, a boundary or a bitmap");
  }
  return w;
}

}  // namespace dsloc
