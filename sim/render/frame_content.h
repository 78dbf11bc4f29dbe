// What one rendered frame shows, as plain data: world geometry, robot, people, scan, particles,
// poses with trails, path, goals, Petri-net marking, status measures, time and seed.
// Source: sim/render/README.md (headless rendering); the localizer fills its fields once it exists.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/common/laser_scan.h"
#include "core/common/pose2.h"
#include "sim/render/world_geometry.h"

namespace dsloc {

struct RobotDraw {
  Pose2 pose;                   // true pose, map frame
  double radius = 0.3;          // m, used when footprint is empty
  std::vector<Vec2> footprint;  // base_link polygon, optional
};

struct PersonDraw {
  Vec2 position;
  double heading = 0.0;  // rad
  double radius = 0.25;  // m
};

// One laser scan placed in the map: `origin` is the laser's pose in the map frame.
struct ScanDraw {
  Pose2 origin;
  LaserScan scan;
  // Per beam: 1 when the localizer judged the beam corrupted (drawn in another colour). Empty or
  // shorter than the scan means "not corrupted" for the missing beams.
  std::vector<std::uint8_t> corrupted;
};

struct ParticleDraw {
  Pose2 pose;
  double weight = 1.0;  // any non-negative scale; drawn relative to the frame's largest weight
};

// Scalar status measures of the paper (eq. (7), reliability, corruption ratio); absent = not known.
struct StatusMeasures {
  std::optional<double> variance_m2;  // v(s), m^2
  std::optional<double> reliability;  // fraction 0..1
  std::optional<double> corruption;   // fraction 0..1
  double variance_threshold_m2 = 30.0;
  double reliability_threshold = 0.5;
  double corruption_threshold = 0.5;
};

struct FrameContent {
  std::shared_ptr<const WorldGeometry> world;  // shared between frames; uploaded once per pointer
  std::optional<RobotDraw> robot;
  std::vector<PersonDraw> people;
  std::vector<ScanDraw> scans;
  std::vector<ParticleDraw> particles;
  std::optional<Pose2> true_pose;
  std::optional<Pose2> odometry_pose;
  std::optional<Pose2> estimated_pose;
  std::vector<Vec2> true_trail;
  std::vector<Vec2> odometry_trail;
  std::vector<Vec2> estimated_trail;
  std::vector<Vec2> path;  // planned path, in order
  std::vector<Vec2> goals;
  // The marked place of each Petri-net category ("P2", "P3", ...). Absent = no localizer running;
  // the panel then reads "localizer: off".
  std::optional<std::vector<std::string>> marking;
  StatusMeasures measures;
  double time = 0.0;  // s
  std::uint64_t seed = 0;
  std::string title;  // e.g. the scenario file
};

}  // namespace dsloc
