// The fault stage between the simulator and the localizer: rewrites the scans and the odometry
// the localizer receives as the scenario's faults say, drawing from its own random stream.
// Source: dsloc scenario schema (scenarios/README.md, Faults); REP-117 scan semantics.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <vector>

#include "core/common/random.h"
#include "scenarios/fault_event.h"
#include "sim/simulation.h"

namespace dsloc {

class SensorFaults {
 public:
  // `faults` as read (ReadFaults); `seed` is the run's: the dropouts draw from its own stream.
  SensorFaults(std::vector<FaultEvent> faults, int physics_hz, std::uint64_t seed);

  bool empty() const { return faults_.empty(); }

  // Once per physics tick, after the step to `tick`: the odometry the localizer is given at this
  // tick, from the wheel odometry. Without an odometry fault so far it is `wheel` itself; from
  // the first one on, the increments of `wheel` are integrated, frozen (none) or scaled by the
  // slip factor on the ticks of a fault's span.
  Pose2 Odometry(std::int64_t tick, const Pose2& wheel);

  // The scans the localizer receives at `tick` from the scans `taken` at it (one laser's), with
  // `truth` and `odometry` (this tick's, from Odometry) in place of the taken ones. A scan of a
  // blackout keeps its geometry and has no ranges; a dropout replaces each range by no return
  // (+inf) with its probability; a scan of a delay span is held and delivered `delay` later, and
  // no scan overtakes an earlier one (after a span the held ones go first).
  std::vector<ScanEvent> Deliver(std::int64_t tick, const std::vector<ScanEvent>& taken,
                                 const Pose2& truth, const Pose2& odometry);

 private:
  bool Active(FaultKind kind, std::int64_t tick, const FaultEvent** which = nullptr) const;
  std::int64_t Ticks(double seconds) const;

  std::vector<FaultEvent> faults_;
  int hz_;
  Rng dropout_rng_;
  std::optional<Pose2> last_wheel_;
  std::optional<Pose2> odometry_;  // integrated since the first odometry fault
  struct Held {
    std::int64_t due;
    ScanEvent event;
  };
  std::deque<Held> held_;
};

}  // namespace dsloc
