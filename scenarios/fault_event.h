// Sensor faults of a closed-loop scenario (`faults:`): what the laser and the odometry deliver
// wrong, and over which span of simulated time. Source: dsloc scenario schema
// (scenarios/README.md).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "core/io/yaml_map.h"

namespace dsloc {

enum class FaultKind {
  kLaserBlackout,  // no scan reaches the localizer (it gets odometry only)
  kBeamDropout,    // each beam of a scan is missing (no return) with probability `fraction`
  kOdometrySlip,   // the wheels spin: the odometry reports `factor` x the motion made
  kFrozenEncoder,  // the odometry reports no motion while the robot moves
  kScanDelay,      // scans reach the localizer `delay` s after they were taken
};

// Caps: faults in one scenario, and the longest scan delay (its queue holds delay x rate scans).
inline constexpr std::size_t kMaxFaults = 100;
inline constexpr double kMaxScanDelaySeconds = 5.0;
inline constexpr double kMaxSlipFactor = 10.0;

struct FaultEvent {
  FaultKind kind = FaultKind::kLaserBlackout;
  double from = 0.0;      // s, the span [from, until) of scan (or odometry) times it affects
  double until = 0.0;     // s
  double fraction = 0.0;  // kBeamDropout: in (0, 1]
  double factor = 1.0;    // kOdometrySlip: in (1, kMaxSlipFactor]
  double delay = 0.0;     // kScanDelay: s, in (0, kMaxScanDelaySeconds], at least one tick
  std::string where;      // file:line:col of the entry, for messages
};

const char* ToString(FaultKind k);

// Reads the `faults:` list of a scenario mapping: unknown keys, wrong types, values out of range,
// spans not inside [0, duration] and two overlapping faults of one kind (or a slip overlapping a
// frozen encoder: both rewrite the odometry) are input errors naming file:line:col and key path.
std::vector<FaultEvent> ReadFaults(YamlMap& scenario, double duration, int physics_hz);

}  // namespace dsloc
