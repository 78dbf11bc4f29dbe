// Reading the `faults:` list of a closed-loop scenario, validated with file:line:col.
// Source: dsloc scenario schema (scenarios/README.md, Faults).
#include <cmath>

#include "scenarios/fault_event.h"
#include "sim/trace_format.h"

namespace dsloc {
namespace {

bool TouchesOdometry(FaultKind k) {
  return k == FaultKind::kOdometrySlip || k == FaultKind::kFrozenEncoder;
}

bool Conflict(FaultKind a, FaultKind b) {
  return a == b || (TouchesOdometry(a) && TouchesOdometry(b));
}

}  // namespace

const char* ToString(FaultKind k) {
  switch (k) {
    case FaultKind::kLaserBlackout:
      return "laser_blackout";
    case FaultKind::kBeamDropout:
      return "beam_dropout";
    case FaultKind::kOdometrySlip:
      return "odometry_slip";
    case FaultKind::kFrozenEncoder:
      return "frozen_encoder";
    case FaultKind::kScanDelay:
      return "scan_delay";
  }
  return "?";
}

std::vector<FaultEvent> ReadFaults(YamlMap& scenario, double duration, int physics_hz) {
  std::vector<FaultEvent> out;
  const std::vector<YamlMap> entries = scenario.MapList("faults");
  if (entries.size() > kMaxFaults) {
    scenario.Fail("faults", "at most " + std::to_string(kMaxFaults) +
                                " faults in a scenario (the cap), got " +
                                std::to_string(entries.size()));
  }
  const std::vector<std::string> kinds{"laser_blackout", "beam_dropout", "odometry_slip",
                                       "frozen_encoder", "scan_delay"};
  for (YamlMap e : entries) {
    FaultEvent f;
    f.where = e.Where("kind");
    if (!e.Has("kind")) e.String("kind");  // required: the error names the key
    const std::string kind = e.Choice("kind", kinds, kinds.front());
    f.kind = static_cast<FaultKind>(std::find(kinds.begin(), kinds.end(), kind) - kinds.begin());
    f.from = e.Number("from", Range::NonNegative());
    f.until = e.Number("until", Range::Positive());
    if (!(f.until > f.from))
      e.Fail("until", "a time after from (" + FormatFixed(f.from, 2) + " s)");
    if (f.until > duration + 1e-9) {
      e.Fail("until",
             "a time within the run: at most the duration (" + FormatFixed(duration, 2) + " s)");
    }
    if (std::llround(f.until * physics_hz) <= std::llround(f.from * physics_hz)) {
      e.Fail("until",
             "a span of at least one physics tick (" + FormatFixed(1.0 / physics_hz, 4) + " s)");
    }
    switch (f.kind) {
      case FaultKind::kBeamDropout:
        f.fraction = e.Number("fraction", Range{0.0, 1.0, true});
        break;
      case FaultKind::kOdometrySlip:
        f.factor = e.Number("factor", Range{1.0, kMaxSlipFactor, true});
        break;
      case FaultKind::kScanDelay:
        f.delay = e.Number("delay", Range{0.0, kMaxScanDelaySeconds, true});
        if (std::llround(f.delay * physics_hz) < 1) {
          e.Fail("delay", "at least one physics tick (" + FormatFixed(1.0 / physics_hz, 4) + " s)");
        }
        break;
      default:
        break;
    }
    e.Finish();
    for (const FaultEvent& g : out) {
      if (Conflict(f.kind, g.kind) && f.from < g.until && g.from < f.until) {
        e.Fail("from", "a span that does not overlap the " + std::string(ToString(g.kind)) +
                           " fault at " + g.where + " ([" + FormatFixed(g.from, 2) + ", " +
                           FormatFixed(g.until, 2) + ") s)");
      }
    }
    out.push_back(f);
  }
  return out;
}

}  // namespace dsloc
