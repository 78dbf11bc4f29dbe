// The names of the localizer's sensor updates, behaviours and position sources (traces, output).
// Source: Lee & Chung (2006) Sec. III-A, sets 5-7 of the net.
#include "core/localizer/discrete_status_localizer.h"

namespace dsloc {

const char* ToString(SensorUpdate u) {
  switch (u) {
    case SensorUpdate::kRisfAsf:
      return "risf+asf";
    case SensorUpdate::kRisf:
      return "risf";
    case SensorUpdate::kSkip:
      return "skip";
  }
  return "?";
}
const char* ToString(Behaviour b) {
  return b == Behaviour::kPathTracking ? "path_tracking" : "random_motion";
}
const char* ToString(PositionSource s) {
  switch (s) {
    case PositionSource::kInitial:
      return "initial";
    case PositionSource::kOdometry:
      return "odometry";
    case PositionSource::kLocalizer:
      return "localizer";
    case PositionSource::kUnknown:
      return "unknown";
  }
  return "?";
}

}  // namespace dsloc
