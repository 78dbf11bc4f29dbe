// The integrated discrete-status localizer.
// Source: Lee & Chung (2006) Sec. III (status measures, Petri-net-based action selection).
#include "core/localizer/discrete_status_localizer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/petri/localization_net.h"
#include "core/filter/resampling.h"
#include "core/filter/sample_init.h"
#include "core/filter/sample_mode.h"
#include "core/status/status_measures.h"

namespace dsloc {
namespace {

// Every k-th beam of the scan, k chosen so that at most `beams` remain (0 = all beams).
LaserScan EvenlySpreadBeams(const LaserScan& scan, int beams) {
  const int n = static_cast<int>(scan.ranges.size());
  if (beams <= 0 || beams >= n) return scan;
  const int step = (n - 1 + beams - 2) / std::max(1, beams - 1);  // rounded up: <= beams kept
  LaserScan out = scan;
  out.angle_increment = scan.angle_increment * step;
  out.ranges.clear();
  for (int i = 0; i < n; i += step) out.ranges.push_back(scan.ranges[static_cast<std::size_t>(i)]);
  return out;
}

BeamFan FanOf(const LaserScan& scan) {
  return {scan.angle_min, scan.angle_increment, static_cast<int>(scan.ranges.size()),
          scan.range_max};
}

// The observation the filter update scores: `full` with only `beams` evenly spread beams.
Observation UpdateObservation(const Observation& full, int beams) {
  Observation obs = full;
  obs.scan = EvenlySpreadBeams(full.scan, beams);
  obs.fan = FanOf(obs.scan);
  return obs;
}

}  // namespace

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

DiscreteStatusLocalizer::DiscreteStatusLocalizer(const OccupancyGrid& map,
                                                 std::optional<FeatureMap> features, PetriNet net,
                                                 Marking initial, const LocalizerParams& params,
                                                 std::uint64_t seed,
                                                 std::optional<Pose2> initial_pose)
    : map_(map),
      features_(std::move(features)),
      params_(params),
      caster_(MakeRayCaster(params.ray_caster, map_)),
      exact_caster_(MakeRayCaster("exact", map_)),
      net_(std::move(net), std::move(initial)),
      filter_(FilterParams{params.counts, params.laser_in_base}),
      motion_rng_(Rng::Stream(seed, "localizer/motion")),
      resample_rng_(Rng::Stream(seed, "localizer/resample")),
      init_rng_(Rng::Stream(seed, "localizer/init")) {
  const MapContext ctx{map_, *caster_, features_ ? &*features_ : nullptr};
  risf_ = MakeSimilarity("risf", ctx, params.similarity);
  if (features_) risf_asf_ = MakeSimilarity("risf+asf", ctx, params.similarity);
  if (initial_pose) {
    filter_.SetSamples(InitGaussian(*initial_pose, params.initial_sd_xy, params.initial_sd_theta,
                                    params.counts.local_samples, init_rng_));
    dead_reckoning_ = initial_pose;
    best_ = initial_pose;
    net_.HandleEvent(net_event::kInitialPose);
  } else {
    filter_.SetSamples(InitUniformFree(map_, params.counts.global_samples, init_rng_));
    spread_pending_ = params.spread_candidates > 1;
  }
  net_.Settle();
}

DiscreteStatusLocalizer::~DiscreteStatusLocalizer() = default;

std::vector<double> DiscreteStatusLocalizer::ReferenceRanges(const Pose2& base,
                                                             const LaserScan& scan) const {
  return exact_caster_->Scan(base * params_.laser_in_base, FanOf(scan));
}

void DiscreteStatusLocalizer::FireSituation(std::string_view yes, std::string_view no,
                                            bool condition) {
  net_.HandleEvent(condition ? yes : no);
}

bool DiscreteStatusLocalizer::DueForUpdate(const Pose2& odometry) const {
  if (!updated_at_odometry_) return true;
  const Pose2 moved = Between(*updated_at_odometry_, odometry);
  return moved.Translation().Norm() >= params_.update_min_translation ||
         std::abs(moved.theta) >= params_.update_min_rotation ||
         scans_since_update_ + 1 >= params_.update_every_scans;
}

// eq. (1): w_i <- eta w_i p(o | s_i, m), then low-variance resampling when the effective sample
// size is low or the adaptive sample count changes; resampled samples are roughened.
bool DiscreteStatusLocalizer::WeighAndResample(const Observation& obs, const Similarity& sim) {
  SampleSet samples = filter_.samples();
  const std::vector<double> scores = sim.Score(obs, filter_.SensorPoses());
  std::vector<double> combined(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) combined[i] = samples[i].weight * scores[i];
  const NormalizedWeights w = Normalize(combined);
  if (!w.degenerate && !samples.empty()) {
    const auto top = std::max_element(w.weights.begin(), w.weights.end());  // first on ties
    best_ = samples[static_cast<std::size_t>(top - w.weights.begin())].pose;
  }
  double mean_score = 0.0;
  for (double v : scores) mean_score += std::isfinite(v) && v > 0.0 ? v : 0.0;
  mean_score /= std::max<std::size_t>(1, scores.size());
  const bool augmented = params_.augmented_alpha_slow > 0.0 && params_.augmented_alpha_fast > 0.0;
  if (augmented) {
    w_slow_ = w_slow_ == 0.0 ? mean_score
                             : w_slow_ + params_.augmented_alpha_slow * (mean_score - w_slow_);
    w_fast_ = w_fast_ == 0.0 ? mean_score
                             : w_fast_ + params_.augmented_alpha_fast * (mean_score - w_fast_);
  }
  for (std::size_t i = 0; i < samples.size(); ++i) samples[i].weight = w.weights[i];
  filter_.SetSamples(samples);
  const double n = static_cast<double>(samples.size());
  const int wanted = AdaptiveSampleCount(SampleVariance(samples), params_.counts);
  if (EffectiveSampleSize(w.weights) >= params_.resample_ess_fraction * n &&
      wanted == static_cast<int>(samples.size())) {
    return w.degenerate;
  }
  filter_.Resample(resample_rng_);
  const double random_fraction =
      augmented && w_slow_ > 0.0 ? std::max(0.0, 1.0 - w_fast_ / w_slow_) : 0.0;
  const int random_count =
      static_cast<int>(std::floor(random_fraction * static_cast<double>(filter_.samples().size())));
  if (random_count > 0) {
    SampleSet mixed = filter_.samples();
    const SampleSet fresh = Spread(random_count, obs);
    std::copy(fresh.begin(), fresh.end(), mixed.end() - random_count);
    for (Sample& q : mixed) q.weight = 1.0 / static_cast<double>(mixed.size());
    filter_.SetSamples(std::move(mixed));
  }
  if (params_.roughening_xy > 0.0 || params_.roughening_theta > 0.0) {
    // While the estimate is not reliable (P8) the jitter grows by `unreliable_roughening`, so a
    // cloud that collapsed next to the true pose can still creep onto it.
    const double k = net_.Has("P8") ? params_.unreliable_roughening : 1.0;
    SampleSet rough = filter_.samples();
    for (Sample& q : rough) {
      q.pose = {
          q.pose.x + resample_rng_.Normal(0.0, k * params_.roughening_xy),
          q.pose.y + resample_rng_.Normal(0.0, k * params_.roughening_xy),
          NormalizeAngle(q.pose.theta + resample_rng_.Normal(0.0, k * params_.roughening_theta))};
    }
    filter_.SetSamples(std::move(rough));
  }
  return w.degenerate;
}

// n samples for a global (re-)search. With spread_candidates k > 1: k n poses uniform over free
// space, weighed by this scan (RISF) and resampled to n, i.e. the first update of a k-times larger
// uniform sample set (sampling importance resampling); the weights are then uniform again.
SampleSet DiscreteStatusLocalizer::Spread(int n, const Observation& obs) {
  const int k = std::max(1, params_.spread_candidates);
  if (k == 1 || n < 1) return InitUniformFree(map_, std::max(1, n), init_rng_);
  SampleSet pool = InitUniformFree(map_, k * n, init_rng_);
  std::vector<Pose2> sensor;
  sensor.reserve(pool.size());
  for (const Sample& q : pool) sensor.push_back(filter_.SensorPose(q.pose));
  const NormalizedWeights w = Normalize(risf_->Score(obs, sensor));
  for (std::size_t i = 0; i < pool.size(); ++i) pool[i].weight = w.weights[i];
  SampleSet out = LowVarianceResample(pool, n, init_rng_);
  for (Sample& q : out) q.weight = 1.0 / static_cast<double>(out.size());
  return out;
}

void DiscreteStatusLocalizer::Respread(const Observation& obs) {
  filter_.SetSamples(Spread(params_.counts.global_samples, obs));
  best_.reset();
  w_slow_ = w_fast_ = 0.0;
  lost_count_ = 0;
  stalled_count_ = 0;
  updated_at_odometry_.reset();
}

LocalizerStep DiscreteStatusLocalizer::Update(const Pose2& odometry, const LaserScan& scan) {
  LocalizerStep step;
  const StatusThresholds& th = params_.thresholds;
  // Prediction: move every sample (and the dead-reckoning pose) by the odometry increment.
  if (last_odometry_) {
    filter_.Predict(*last_odometry_, odometry, params_.motion, motion_rng_);
    const Pose2 increment = Between(*last_odometry_, odometry);
    if (dead_reckoning_) dead_reckoning_ = *dead_reckoning_ * increment;
    if (best_) best_ = *best_ * increment;
  }
  last_odometry_ = odometry;

  // Situation events known before the update: geometry (t1/t2, eq. (5)-(6)) and dynamics
  // (t3/t4, corruption ratio against the dead-reckoning pose, Sec. III-E). While the position
  // is unknown (P17) there is no dead-reckoning pose: the ratio is undefined (NaN). A random
  // sample as reference would call every scene dynamic and stop the global search for good.
  // The scan's Hough lines feed only the polygonal test and ASF, and both need a feature map:
  // without one the (costly) transform is skipped.
  Observation full{scan, FanOf(scan), {}};
  if (features_) full.lines = ExtractScanLines(scan, params_.hough);
  const double res_deg = std::abs(scan.angle_increment) * 180.0 / std::numbers::pi;
  step.status.polygonal = IsPolygonal(features_.has_value(), full.lines, res_deg, params_.hough);
  FireSituation(net_event::kPoly, net_event::kNpoly, step.status.polygonal);
  step.status.corruption_percent = std::numeric_limits<double>::quiet_NaN();
  if (dead_reckoning_) {
    const std::vector<double> ref = ReferenceRanges(*dead_reckoning_, scan);
    step.status.corruption_percent =
        CorruptionPercent(InformativeBeams(scan, ref), ref, th.range_error_fraction);
    step.status.dynamic = step.status.corruption_percent > th.corruption_percent;
    FireSituation(net_event::kDynamic, net_event::kStatic, step.status.dynamic);
  } else {
    // No position, no evidence of people: the environment counts as static again (t3), or the
    // net would skip every update (P11) and never find the robot.
    step.status.dynamic = false;
    FireSituation(net_event::kDynamic, net_event::kStatic, false);
  }
  net_.Settle();

  // Sensor update chosen by set 5: P9 RISF+ASF, P10 RISF, P11 prediction only.
  step.update = net_.Has("P9")    ? SensorUpdate::kRisfAsf
                : net_.Has("P10") ? SensorUpdate::kRisf
                                  : SensorUpdate::kSkip;
  if (!params_.status_switching) step.update = SensorUpdate::kRisf;
  if (step.update == SensorUpdate::kRisfAsf && !risf_asf_) step.update = SensorUpdate::kRisf;
  if (step.update != SensorUpdate::kSkip && DueForUpdate(odometry)) {
    const Observation obs = UpdateObservation(full, params_.update_beams);
    const Similarity& sim = step.update == SensorUpdate::kRisfAsf ? *risf_asf_ : *risf_;
    if (spread_pending_) {
      // The first update of a global start: the uniform samples are drawn again from the
      // larger, scan-weighed pool (see Spread).
      filter_.SetSamples(Spread(static_cast<int>(filter_.samples().size()), obs));
      best_.reset();
      spread_pending_ = false;
    } else {
      step.degenerate = WeighAndResample(obs, sim);
    }
    updated_at_odometry_ = odometry;
    scans_since_update_ = 0;
  } else {
    ++scans_since_update_;
  }

  // Situation events after the update: v(s) (t5/t6, eq. (7)) and reliability at the best
  // sample (t7/t8, Sec. III-D).
  // best_ref, best_informative: the reference ranges at step.best and the scan's informative
  // beams against them, kept for the lost test below.
  std::vector<double> best_ref;
  LaserScan best_informative;
  auto measure_after_update = [&] {
    // Equal weights (a fresh spread) carry the probability in the samples' density alone.
    step.best = ModeEstimate(filter_.samples(), best_ ? *best_ : ModeSample(filter_.samples()));
    step.status.variance_m2 = SampleVariance(filter_.samples());
    best_ref = ReferenceRanges(step.best, scan);
    best_informative = InformativeBeams(scan, best_ref);
    step.status.reliability_percent =
        ReliabilityPercent(best_informative, best_ref, th.range_error_fraction);
    step.status.global = step.status.variance_m2 > th.variance_m2;
    step.status.reliable = step.status.reliability_percent >= th.reliability_percent;
    FireSituation(net_event::kGlobal, net_event::kLocal, step.status.global);
    FireSituation(net_event::kReliable, net_event::kNotReliable, step.status.reliable);
    net_.Settle();
  };
  measure_after_update();

  // Beyond the paper: the local estimate keeps failing to explain the scan, and either the scene
  // is static or beams read through where the map has walls (people only shorten ranges): the
  // robot is lost (kidnapped, or converged on a look-alike place); spread the samples again so
  // the net returns to P6/P17.
  step.long_percent = LongerPercent(best_informative, best_ref, th.range_error_fraction);
  const bool inconsistent = step.long_percent > params_.inconsistent_long_percent;
  // Unreliable (P8) and static or inconsistent, or so inconsistent that reliability does not
  // matter: a look-alike place (often the 180-degree twin) explains most beams but lengthens some.
  const bool very_inconsistent = step.long_percent > params_.lost_long_percent;
  const bool lost_now =
      net_.Has("P5") && (very_inconsistent || (net_.Has("P8") && (net_.Has("P3") || inconsistent)));
  lost_count_ = lost_now ? lost_count_ + 1 : 0;
  // Skipping (P11) keeps the marking as it is: a wrong estimate that makes a static scene look
  // dynamic (most beams shorter than it predicts, as with people) would never be corrected. A
  // crowd moves on; a scene that stays "dynamic" this long while unreliable is taken as lost.
  const bool stalled = net_.Has("P5") && net_.Has("P8") && net_.Has("P11");
  stalled_count_ = stalled ? stalled_count_ + 1 : 0;
  if ((params_.lost_after_updates > 0 && lost_count_ >= params_.lost_after_updates) ||
      (params_.lost_after_skipped_scans > 0 &&
       stalled_count_ >= params_.lost_after_skipped_scans)) {
    Respread(UpdateObservation(full, params_.update_beams));
    step.respread = true;
    measure_after_update();
  }

  // Set 7: where the robot position comes from.
  step.source = net_.Has("P16")   ? PositionSource::kLocalizer
                : net_.Has("P15") ? PositionSource::kOdometry
                : net_.Has("P14") ? PositionSource::kInitial
                                  : PositionSource::kUnknown;
  if (!params_.status_switching) step.source = PositionSource::kLocalizer;
  switch (step.source) {
    case PositionSource::kLocalizer:
      dead_reckoning_ = step.best;
      break;
    case PositionSource::kUnknown:
      dead_reckoning_.reset();
      break;
    default:
      break;  // P14 / P15: keep integrating odometry from the last known position
  }
  step.position = dead_reckoning_;
  step.behaviour = net_.Has("P12") ? Behaviour::kPathTracking : Behaviour::kRandomMotion;
  step.samples = static_cast<int>(filter_.samples().size());
  step.marking = net_.marking().MarkedPlaces(net_.net());
  return step;
}

}  // namespace dsloc
