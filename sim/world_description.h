// A static world as data: walls with doors, rectangular, round and polygonal exhibits, arcs,
// or a ROS map_server bitmap. Source: dsloc world schema (sim/README.md).
#pragma once

#include <string>
#include <vector>

#include "core/common/pose2.h"

namespace dsloc {

struct Door {
  double at = 0.0;     // m along the wall from its start to the door's centre
  double width = 0.9;  // m
  bool open = true;    // a closed door is a thin panel filling the gap
};

struct Wall {
  Vec2 from, to;
  double thickness = 0.2;  // m
  double height = 2.5;     // m
  std::vector<Door> doors;
};

struct Box {
  Vec2 center;
  Vec2 size;           // m, full extents along the box's own axes
  double angle = 0.0;  // rad
  double height = 1.0;
};

struct Circle {
  Vec2 center;
  double radius = 0.2;
  double height = 2.0;
};

// A convex polygon exhibit (3..8 vertices, counter-clockwise).
struct Polygon {
  std::vector<Vec2> vertices;
  double height = 1.0;
};

// A curved exhibit or wall: an arc of a circle, built from short boxes.
struct CurvedWall {
  Vec2 center;
  double radius = 1.0;
  double from = 0.0, to = 3.14159265358979323846;  // rad
  double thickness = 0.1;
  double height = 1.5;
};

struct WorldDescription {
  std::string name;
  std::vector<Wall> walls;
  std::vector<Box> boxes;
  std::vector<Circle> circles;
  std::vector<Polygon> polygons;
  std::vector<CurvedWall> arcs;
  std::string bitmap_yaml;  // a map_server map turned into chain shapes (optional)
  double bitmap_height = 2.5;
};

}  // namespace dsloc
