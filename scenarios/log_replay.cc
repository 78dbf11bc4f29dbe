// Replays a recorded sequence through the discrete-status localizer.
// Source: Lee & Chung (2006) Sec. III; core/LOCALIZER.md.
#include "scenarios/log_replay.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <utility>

#include "core/features/feature_map.h"
#include "core/io/petri_net_yaml.h"
#include "core/localizer/discrete_status_localizer.h"
#include "core/matching/scan_odometry.h"
#include "sim/trace_format.h"

namespace dsloc {

ReplayResult ReplayLog(const MapSource& src, const OccupancyGrid& map,
                       const ReplayOptions& options) {
  std::optional<FeatureMap> features;
  if (options.features) features = ExtractFeatureMap(map);
  LoadedPetriNet net = LoadLocalizationNet();
  LocalizerParams params = options.params;
  params.laser_in_base = src.laser_mount;
  std::optional<Pose2> start;
  if (options.initial_pose_known && !src.reference.empty()) start = src.reference.front();
  DiscreteStatusLocalizer loc(map, features, std::move(net.net), std::move(net.initial), params,
                              options.seed, start);
  ReplayResult out;
  out.scans = src.inputs.size();
  std::vector<Pose2> est, ref, est16, ref16;  // after the first P16; while in P16
  std::vector<UpdateRecord> records;          // every scan, for the published-error figures
  records.reserve(src.inputs.size());
  out.rows.reserve(src.inputs.size());
  out.motion_from_scans = MotionFromScans(src, options.motion);
  std::optional<ScanOdometry> scan_odometry;
  if (out.motion_from_scans) scan_odometry.emplace(map, params.laser_in_base);
  std::optional<Pose2> estimate;  // the last estimate while the localizer had a position
  for (std::size_t i = 0; i < src.inputs.size(); ++i) {
    const Pose2 odometry =
        scan_odometry ? scan_odometry->Next(src.inputs[i].scan, estimate) : src.inputs[i].odometry;
    const LocalizerStep s = loc.Update(odometry, src.inputs[i].scan);
    estimate = s.position ? std::optional<Pose2>(s.best) : std::nullopt;
    const double t = src.times[i];
    if (options.on_scan) options.on_scan(i, odometry, s, loc);
    if (out.timeline.empty() || s.marking != out.timeline.back().marking) {
      out.timeline.push_back({t, i, s.marking, Distance(s.best, src.reference[i])});
    }
    UpdateRecord u;
    u.time = t;
    u.marking = s.marking;
    if (s.position) {
      u.position_error = Distance(*s.position, src.reference[i]);
      u.position_angle_error = AngleDistance(s.position->theta, src.reference[i].theta);
    }
    records.push_back(std::move(u));
    out.rows.push_back({t, s.marking, s.source, s.position, s.best, src.reference[i], s.status,
                        s.respread, s.re_registered});
    const bool in_p16 = s.source == PositionSource::kLocalizer;
    if (in_p16 && !out.first_p16_s) out.first_p16_s = t;
    if (out.first_p16_s) {
      est.push_back(s.best);
      ref.push_back(src.reference[i]);
    }
    if (in_p16) {
      est16.push_back(s.best);
      ref16.push_back(src.reference[i]);
    }
    if (options.progress && (i + 1) % 100 == 0) options.progress(i + 1, src.inputs.size());
  }
  out.after_p16 = CompareTrajectories(est, ref);
  out.in_p16 = CompareTrajectories(est16, ref16);
  out.published = MeasurePublishedError(records, PublishedErrorBounds{});
  return out;
}

namespace {

std::string Number(double v, int digits) { return std::isfinite(v) ? FormatFixed(v, digits) : ""; }

std::string PoseFields(const std::optional<Pose2>& p) {
  if (!p) return ",,";
  return FormatFixed(p->x, 4) + "," + FormatFixed(p->y, 4) + "," + FormatFixed(p->theta, 5);
}

}  // namespace

std::string ReplayCsv(const std::vector<ReplayScanRow>& rows) {
  std::string csv =
      "scan,time_s,marking,source,x,y,theta,best_x,best_y,best_theta,ref_x,ref_y,ref_theta,"
      "published_error_m,published_angle_error_deg,best_error_m,variance_m2,reliability_percent,"
      "corruption_percent,respread,re_registered\n";
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const ReplayScanRow& r = rows[i];
    std::string marking;
    for (const std::string& m : r.marking) marking += (marking.empty() ? "" : " ") + m;
    const double angle =
        r.position ? AngleDistance(r.position->theta, r.reference.theta) * 180.0 / std::numbers::pi
                   : std::numeric_limits<double>::quiet_NaN();
    csv += std::to_string(i) + "," + FormatFixed(r.time, 3) + "," + marking + "," +
           ToString(r.source) + "," + PoseFields(r.position) + "," + PoseFields(r.best) + "," +
           PoseFields(r.reference) + "," +
           (r.position ? FormatFixed(Distance(*r.position, r.reference), 4) : "") + "," +
           Number(angle, 2) + "," + FormatFixed(Distance(r.best, r.reference), 4) + "," +
           Number(r.status.variance_m2, 4) + "," + Number(r.status.reliability_percent, 2) + "," +
           Number(r.status.corruption_percent, 2) + "," + (r.respread ? "1" : "0") + "," +
           (r.re_registered ? "1" : "0") + "\n";
  }
  return csv;
}

}  // namespace dsloc
