// Builds FrameContent from a running Simulation by const observation: robot, people, latest scan
// per laser, true and odometry poses with trails; the localizer's fields stay empty.
// Source: sim/render/README.md (frame_content.h, SimFrameRecorder).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sim/render/frame_content.h"
#include "sim/simulation.h"

namespace dsloc {

class SimFrameRecorder {
 public:
  SimFrameRecorder(const PhysicsWorld& world, const RobotDescription& robot, std::uint64_t seed,
                   std::string title);

  // Keeps the scan as the latest of its laser (call for every ScanEvent a Step returns).
  void OnScan(const ScanEvent& e);
  // Flags the beams of laser `laser`'s latest scan judged corrupted (until its next scan).
  void MarkCorrupted(std::size_t laser, std::vector<std::uint8_t> corrupted);
  // The frame at the current state; also extends the trails.
  FrameContent Frame(const RobotBody& robot, const Crowd& crowd, double time);
  const std::shared_ptr<const WorldGeometry>& world() const { return world_; }

 private:
  std::shared_ptr<const WorldGeometry> world_;
  RobotDescription robot_;
  std::uint64_t seed_;
  std::string title_;
  std::vector<ScanDraw> latest_;        // by laser index
  std::vector<std::uint8_t> has_scan_;  // by laser index
  std::vector<Vec2> true_trail_, odometry_trail_;
};

}  // namespace dsloc
