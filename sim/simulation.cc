// One simulated run in integer ticks.
// Source: dsloc determinism rules; Box2D fixed-step integration.
#include "sim/simulation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dsloc {

Simulation::Simulation(const SimConfig& config)
    : hz_(config.physics_hz),
      dt_(1.0 / config.physics_hz),
      world_(std::make_unique<PhysicsWorld>(config.world, config.bitmap)),
      crowd_(config.crowd, config.seed),
      force_period_(std::max(1, config.physics_hz / std::max(1, config.crowd.force_hz))) {
  robot_ = std::make_unique<RobotBody>(*world_, config.robot, config.start, config.seed, 0);
  const std::size_t n = config.robot.lasers.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double period = hz_ / config.robot.lasers[i].rate_hz;
    if (std::abs(period - std::round(period)) > 1e-9 || period < 1.0) {
      throw std::invalid_argument("laser '" + config.robot.lasers[i].name + "': rate " +
                                  std::to_string(config.robot.lasers[i].rate_hz) +
                                  " Hz must divide the physics rate " + std::to_string(hz_) +
                                  " Hz");
    }
    periods_.push_back(static_cast<int>(std::round(period)));
    // Several lasers fire on spread phases so their scans never share a tick.
    phases_.push_back(static_cast<int>(i * static_cast<std::size_t>(periods_.back()) / n));
  }
}

std::vector<ScanEvent> Simulation::Step() {
  crowd_.Update(*world_, time(), dt_, {robot_->TruePose().Translation(), robot_->body()},
                tick_ % force_period_ == 0);
  robot_->BeforePhysics(dt_);
  world_->Step(dt_);
  ++tick_;
  std::vector<ScanEvent> events;
  for (std::size_t i = 0; i < periods_.size(); ++i) {
    if (tick_ % periods_[i] != phases_[i]) continue;
    const Pose2 truth = robot_->TruePose();
    events.push_back({tick_, static_cast<int>(i),
                      robot_->lasers()[i].Scan(*world_, truth, robot_->body(), crowd_.Discs()),
                      truth, robot_->OdometryPose()});
  }
  return events;
}

}  // namespace dsloc
