// Replays a recorded sequence through the discrete-status localizer.
// Source: Lee & Chung (2006) Sec. III; core/LOCALIZER.md.
#include "scenarios/log_replay.h"

#include <utility>

#include "core/features/feature_map.h"
#include "core/io/petri_net_yaml.h"
#include "core/localizer/discrete_status_localizer.h"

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
  for (std::size_t i = 0; i < src.inputs.size(); ++i) {
    const LocalizerStep s = loc.Update(src.inputs[i].odometry, src.inputs[i].scan);
    const double t = src.times[i];
    if (options.on_scan) options.on_scan(i, s, loc);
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

}  // namespace dsloc
