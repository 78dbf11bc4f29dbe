// The fault stage between the simulator and the localizer.
// Source: dsloc scenario schema (scenarios/README.md, Faults).
#include "scenarios/sensor_faults.h"

#include <cmath>

namespace dsloc {
namespace {

// The increment `d` scaled by `f` (0: no motion; a slip: f times the motion made).
Pose2 Scaled(const Pose2& d, double f) { return {f * d.x, f * d.y, f * d.theta}; }

}  // namespace

SensorFaults::SensorFaults(std::vector<FaultEvent> faults, int physics_hz, std::uint64_t seed)
    : faults_(std::move(faults)),
      hz_(physics_hz),
      dropout_rng_(Rng::Stream(seed, "faults/dropout")) {}

std::int64_t SensorFaults::Ticks(double seconds) const { return std::llround(seconds * hz_); }

bool SensorFaults::Active(FaultKind kind, std::int64_t tick, const FaultEvent** which) const {
  for (const FaultEvent& f : faults_) {
    if (f.kind == kind && tick >= Ticks(f.from) && tick < Ticks(f.until)) {
      if (which) *which = &f;
      return true;
    }
  }
  return false;
}

Pose2 SensorFaults::Odometry(std::int64_t tick, const Pose2& wheel) {
  const FaultEvent* slip = nullptr;
  const bool frozen = Active(FaultKind::kFrozenEncoder, tick);
  const bool slipping = Active(FaultKind::kOdometrySlip, tick, &slip);
  if ((frozen || slipping) && !odometry_) odometry_ = last_wheel_.value_or(wheel);
  if (odometry_ && last_wheel_) {
    const Pose2 moved = Between(*last_wheel_, wheel);
    const double f = frozen ? 0.0 : slipping ? slip->factor : 1.0;
    *odometry_ = *odometry_ * Scaled(moved, f);
  }
  last_wheel_ = wheel;
  return odometry_.value_or(wheel);
}

std::vector<ScanEvent> SensorFaults::Deliver(std::int64_t tick, const std::vector<ScanEvent>& taken,
                                             const Pose2& truth, const Pose2& odometry) {
  for (const ScanEvent& t : taken) {
    ScanEvent e = t;
    if (Active(FaultKind::kLaserBlackout, e.tick)) e.scan.scan.ranges.clear();
    const FaultEvent* f = nullptr;
    if (Active(FaultKind::kBeamDropout, e.tick, &f)) {
      for (double& r : e.scan.scan.ranges) {
        if (dropout_rng_.Uniform() < f->fraction) r = kNoReturn;
      }
    }
    const std::int64_t due =
        Active(FaultKind::kScanDelay, e.tick, &f) ? e.tick + Ticks(f->delay) : e.tick;
    held_.push_back({due, std::move(e)});
  }
  std::vector<ScanEvent> out;
  while (!held_.empty() && held_.front().due <= tick) {
    ScanEvent e = std::move(held_.front().event);
    held_.pop_front();
    e.tick = tick;
    e.true_pose = truth;
    e.odometry_pose = odometry;
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace dsloc
