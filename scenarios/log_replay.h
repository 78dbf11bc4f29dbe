// Replays a recorded (odometry, scan) sequence through the discrete-status localizer from an
// unknown (or the first reference) start, on a given map, and measures the estimate against the
// reference poses. Source: Lee & Chung (2006) Sec. III (global localization to tracking);
// core/LOCALIZER.md.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/common/trajectory_error.h"
#include "core/localizer/discrete_status_localizer.h"
#include "core/localizer/localizer_params.h"
#include "scenarios/map_source.h"
#include "scenarios/published_error.h"

namespace dsloc {

// A scan at which the marking changed (the first scan included).
struct ReplayMarkingChange {
  double time = 0.0;  // s since the first scan
  std::size_t scan = 0;
  std::vector<std::string> marking;
  double error_m = 0.0;  // best sample vs reference pose
};

// One scan of the replay: what the localizer decided and published, against the reference.
struct ReplayScanRow {
  double time = 0.0;  // s since the first scan
  std::vector<std::string> marking;
  PositionSource source = PositionSource::kUnknown;
  std::optional<Pose2> position;  // published (none in P17)
  Pose2 best;                     // the estimate
  Pose2 reference;
  StatusReport status;
  bool respread = false, re_registered = false;
};

struct ReplayResult {
  std::size_t scans = 0;
  bool motion_from_scans = false;     // the motion came from the scans, not the log's odometry
  std::optional<double> first_p16_s;  // the first scan whose position the localizer published
  TrajectoryError after_p16;          // best sample vs reference from the first P16 on
  TrajectoryError in_p16;             // ... on the scans in P16 only
  // The published pose (P16 scans) against the reference, with the default bounds.
  PublishedErrorFigures published;
  std::vector<ReplayMarkingChange> timeline;
  std::vector<ReplayScanRow> rows;  // every scan
};

struct ReplayOptions {
  LocalizerParams params;  // laser_in_base is taken from the source
  bool features = false;   // extract a feature map from `map` (ASF, P1/P9)
  // Start around the source's first reference pose (t14 -> P14) instead of uniform (P17).
  bool initial_pose_known = false;
  std::uint64_t seed = 1;
  // From the scans: against the previous scan until the localizer has a position, then against
  // the map around its estimate (core/matching/scan_odometry.h).
  MotionSource motion = MotionSource::kAuto;
  // Called after every 100th scan with (scans done, scans in the source).
  std::function<void(std::size_t done, std::size_t total)> progress;
  // Called after the update of every scan (index into the source) with the odometry pose the
  // localizer was given (the source's, or the one from the scans), its step and the localizer
  // (samples, net log); read only.
  std::function<void(std::size_t scan, const Pose2& odometry, const LocalizerStep&,
                     const DiscreteStatusLocalizer&)>
      on_scan;
};

ReplayResult ReplayLog(const MapSource& source, const OccupancyGrid& map,
                       const ReplayOptions& options);

// CSV of the rows: time, marking, position source, published pose, estimate, reference, their
// errors, the status measures (NaN written as empty) and the spread / re-registration flags.
std::string ReplayCsv(const std::vector<ReplayScanRow>& rows);

}  // namespace dsloc
