// Builds FrameContent from a running Simulation by observing it.
// Source: sim/render/README.md (simulation-only frames).
#include "sim/render/sim_frame_recorder.h"

#include <utility>

namespace dsloc {
namespace {

constexpr double kTrailStep = 0.02;  // m between two stored trail points

void Extend(std::vector<Vec2>& trail, Vec2 p) {
  if (trail.empty() || (trail.back() - p).Norm() >= kTrailStep) trail.push_back(p);
}

}  // namespace

SimFrameRecorder::SimFrameRecorder(const PhysicsWorld& world, const RobotDescription& robot,
                                   std::uint64_t seed, std::string title)
    : world_(std::make_shared<WorldGeometry>(ExtractWorldGeometry(world))),
      robot_(robot),
      seed_(seed),
      title_(std::move(title)),
      latest_(robot.lasers.size()),
      has_scan_(robot.lasers.size(), 0) {}

void SimFrameRecorder::OnScan(const ScanEvent& e) {
  const auto i = static_cast<std::size_t>(e.laser);
  if (i >= latest_.size()) return;
  latest_[i].origin = e.true_pose * robot_.lasers[i].pose;
  latest_[i].scan = e.scan.scan;
  latest_[i].corrupted.clear();
  has_scan_[i] = 1;
}

void SimFrameRecorder::MarkCorrupted(std::size_t laser, std::vector<std::uint8_t> corrupted) {
  if (laser < latest_.size() && has_scan_[laser]) latest_[laser].corrupted = std::move(corrupted);
}

FrameContent SimFrameRecorder::Frame(const RobotBody& robot, const Crowd& crowd, double time) {
  FrameContent c;
  c.world = world_;
  const Pose2 truth = robot.TruePose();
  const Pose2 odometry = robot.OdometryPose();
  c.robot = RobotDraw{truth, robot_.radius, robot_.footprint};
  for (const PedestrianState& p : crowd.States()) {
    c.people.push_back({p.position, p.heading, p.radius});
  }
  for (std::size_t i = 0; i < latest_.size(); ++i) {
    if (has_scan_[i]) c.scans.push_back(latest_[i]);
  }
  Extend(true_trail_, truth.Translation());
  Extend(odometry_trail_, odometry.Translation());
  c.true_pose = truth;
  c.odometry_pose = odometry;
  c.true_trail = true_trail_;
  c.odometry_trail = odometry_trail_;
  c.time = time;
  c.seed = seed_;
  c.title = title_;
  return c;
}

}  // namespace dsloc
