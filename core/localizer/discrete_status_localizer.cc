// The integrated discrete-status localizer.
// Source: Lee & Chung (2006) Sec. III (status measures, Petri-net-based action selection).
#include "core/localizer/discrete_status_localizer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "core/filter/sample_init.h"
#include "core/filter/sample_mode.h"
#include "core/filter/sample_variance.h"
#include "core/localizer/re_registration.h"
#include "core/localizer/scan_informed_spread.h"
#include "core/localizer/update_observation.h"
#include "core/petri/localization_net.h"
#include "core/status/status_measures.h"

namespace dsloc {
FilterParams FilterParamsOf(const LocalizerParams& p) {
  FilterParams f;
  f.counts = p.counts;
  f.laser_in_base = p.laser_in_base;
  f.variance_threshold_m2 = p.thresholds.variance_m2;
  f.resample_ess_fraction = p.resample_ess_fraction;
  f.roughening_xy = p.roughening_xy;
  f.roughening_theta = p.roughening_theta;
  f.augmented_alpha_slow = p.augmented_alpha_slow;
  f.augmented_alpha_fast = p.augmented_alpha_fast;
  return f;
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
      places_(ResolveLocalizerPlaces(net_.net())),
      filter_(FilterParamsOf(params)),
      lost_(params.lost),
      motion_rng_(Rng::Stream(seed, "localizer/motion")),
      resample_rng_(Rng::Stream(seed, "localizer/resample")),
      init_rng_(Rng::Stream(seed, "localizer/init")),
      rival_rng_(Rng::Stream(seed, "localizer/rival")) {
  ValidateAmbiguityParams(params.ambiguity);
  ValidateReRegistrationParams(params.re_registration);
  ValidateEstimateRefinementParams(params.refinement);
  if (params.refinement.enabled)
    refiner_ = std::make_unique<EstimateRefiner>(map_, params.refinement);
  const MapContext ctx{map_, *caster_, features_ ? &*features_ : nullptr};
  risf_ = MakeSimilarity("risf", ctx, params.similarity);
  if (features_) risf_asf_ = MakeSimilarity("risf+asf", ctx, params.similarity);
  if (initial_pose) {
    filter_.SetSamples(InitGaussian(*initial_pose, params.initial_sd_xy, params.initial_sd_theta,
                                    params.counts.local_samples, init_rng_),
                       *initial_pose);
    dead_reckoning_ = initial_pose;
    confirmed_ = true;  // given, not searched for: nothing to confirm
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

// n samples for a global (re-)search (spread_candidates k: SIR from k n uniform poses).
SampleSet DiscreteStatusLocalizer::Spread(int n, const Observation& obs) {
  return ScanInformedSpread({map_, *risf_, params_.laser_in_base, params_.spread_candidates}, n,
                            obs, init_rng_);
}

void DiscreteStatusLocalizer::Respread(const Observation& obs) {
  filter_.SetSamples(Spread(params_.counts.global_samples, obs));  // no best sample yet
  filter_.ResetScoreAverages();
  lost_.Reset();
  updated_at_odometry_.reset();
  ResetConfirmation();
}

LocalizerStep DiscreteStatusLocalizer::Update(const Pose2& odometry, const LaserScan& scan) {
  LocalizerStep step;
  const StatusThresholds& th = params_.thresholds;
  // Prediction: move every sample (and the dead-reckoning pose) by the odometry increment.
  const Pose2 moved = last_odometry_ ? Between(*last_odometry_, odometry) : Pose2{};
  if (last_odometry_) {
    filter_.Predict(*last_odometry_, odometry, params_.motion, motion_rng_);
    if (dead_reckoning_) dead_reckoning_ = *dead_reckoning_ * moved;
  }
  last_odometry_ = odometry;

  // Situation events known before the update: geometry (t1/t2, eq. (5)-(6)) and dynamics
  // (t3/t4, corruption ratio against the dead-reckoning pose, Sec. III-E). While the position
  // is unknown (P17) there is no dead-reckoning pose: the ratio is undefined (NaN). A random
  // sample as reference would call every scene dynamic and stop the global search for good.
  // The scan's Hough lines feed only the polygonal test and ASF, and both need a feature map:
  // without one the (costly) transform is skipped.
  // Beyond the paper: a scan without a usable beam measures nothing (LOCALIZER.md, Blind scans).
  const bool blind = UsableBeams(scan) == 0;
  blind_travel_ = blind ? blind_travel_ + moved.Translation().Norm() : 0.0;
  const bool pause = blind && blind_travel_ <= params_.re_registration.max_blind_m;
  Observation full{scan, FanOf(scan), {}};
  if (features_) full.lines = ExtractScanLines(scan, params_.hough);
  const double res_deg = std::abs(scan.angle_increment) * 180.0 / std::numbers::pi;
  const bool polygonal = IsPolygonal(features_.has_value(), full.lines, res_deg, params_.hough);
  // No position, no evidence of people: NaN > threshold is false, so the environment counts as
  // static again (t3); otherwise the net would skip every update (P11) and never find the robot.
  constexpr double kUnknown = std::numeric_limits<double>::quiet_NaN();
  double corruption = kUnknown;
  // The dead-reckoning pose with its reference ranges; kept (as matched) for the estimate's
  // refinement after the update.
  std::optional<Refinement> prediction;
  if (dead_reckoning_) {
    Refinement at = RangesAt(scan, *dead_reckoning_);
    corruption = CorruptionPercent(at.informative, at.ranges, th.range_error_fraction);
    // Beyond the paper: after a published scan the prediction is matched with the scan (as the
    // estimate is below) and taken, the samples carried with it, when fewer beams disagree.
    if (published_ && !blind) {
      if (std::optional<Refinement> r = Refined(scan, *dead_reckoning_)) {
        const double at_match =
            CorruptionPercent(r->informative, r->ranges, th.range_error_fraction);
        if (at_match < corruption) {
          CarrySamples(*dead_reckoning_, r->pose);
          dead_reckoning_ = r->pose;
          at = std::move(*r);
          corruption = at_match;
        }
      }
    }
    const ReRegistrationParams& rr = params_.re_registration;
    if (published_ && !blind && scans_since_dynamic_ >= rr.after_dynamic_scans &&
        corruption > 100.0 - rr.below_reliability) {
      if (const std::optional<double> at_match = ReRegister(scan, moved, at.ranges)) {
        step.re_registered = true;
        corruption = *at_match;
      }
    }
    if (refiner_ && published_ && !blind) {
      prediction = step.re_registered ? RangesAt(scan, *dead_reckoning_) : std::move(at);
    }
  }
  step.status = EvaluateStatus(kUnknown, kUnknown, corruption, polygonal, th);
  if (blind) step.status.dynamic = true;
  if (!blind) FireSituation(net_event::kPoly, net_event::kNpoly, step.status.polygonal);
  FireSituation(net_event::kDynamic, net_event::kStatic, step.status.dynamic);
  net_.Settle();
  // A pause (a short blackout) is dynamic for the net only: no people are near for its sake (the
  // hold-off after a crowd does not restart), and the laser was seen failing (a fault).
  if (!pause)
    scans_since_dynamic_ = step.status.dynamic ? 0 : std::min(scans_since_dynamic_ + 1, 1 << 30);
  scans_since_fault_ = pause ? 0 : std::min(scans_since_fault_ + 1, 1 << 30);

  // Sensor update chosen by set 5: P9 RISF+ASF, P10 RISF, P11 prediction only.
  step.update = Marked(places_.risf_asf) ? SensorUpdate::kRisfAsf
                : Marked(places_.risf)   ? SensorUpdate::kRisf
                                         : SensorUpdate::kSkip;
  if (!params_.status_switching) step.update = SensorUpdate::kRisf;
  if (step.update == SensorUpdate::kRisfAsf && !risf_asf_) step.update = SensorUpdate::kRisf;
  if (blind) step.update = SensorUpdate::kSkip;
  bool updated = false;
  if (step.update != SensorUpdate::kSkip && DueForUpdate(odometry)) {
    const Observation obs = UpdateObservation(full, params_.update_beams);
    const Similarity& sim = step.update == SensorUpdate::kRisfAsf ? *risf_asf_ : *risf_;
    if (spread_pending_) {
      // The first update of a global start: the uniform samples are drawn again from the
      // larger, scan-weighed pool (see Spread).
      filter_.SetSamples(Spread(static_cast<int>(filter_.samples().size()), obs));
      spread_pending_ = false;
    } else {
      // eq. (1) and the resampling after it; Augmented MCL's random samples (RandomSamples).
      // While the estimate is not reliable (P8) the roughening grows by `unreliable_roughening`,
      // so a cloud that collapsed next to the true pose can still creep onto it.
      const double roughening = Marked(places_.unreliable) ? params_.unreliable_roughening : 1.0;
      filter_.Update(obs, sim, resample_rng_, RandomSamples(obs), roughening);
    }
    updated_at_odometry_ = odometry;
    scans_since_update_ = 0;
    updated = true;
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
    const SampleSet& samples = filter_.samples();
    step.best = ModeEstimate(samples, filter_.best() ? *filter_.best() : ModeSample(samples));
    best_ref = ReferenceRanges(step.best, scan);
    best_informative = InformativeBeams(scan, best_ref);
    const double variance = SampleVariance(samples);
    if (refiner_ && !blind && variance <= th.variance_m2) {
      Refinement r = RefineEstimate(
          scan, {step.best, std::move(best_ref), std::move(best_informative)}, prediction);
      step.best = r.pose;
      best_ref = std::move(r.ranges);
      best_informative = std::move(r.informative);
    }
    const double reliability =
        ReliabilityPercent(best_informative, best_ref, th.range_error_fraction);
    step.status = EvaluateStatus(variance, reliability, step.status.corruption_percent,
                                 step.status.polygonal, th);
    // A published estimate that jumps (another mode of the samples took the lead) is a new
    // convergence: it is checked again before it is published.
    const AmbiguityParams& a = params_.ambiguity;
    if (confirmed_ && dead_reckoning_ &&
        (Distance(step.best, *dead_reckoning_) > a.radius ||
         AngleDistance(step.best.theta, dead_reckoning_->theta) > a.angle)) {
      ResetConfirmation();
    }
    if (a.enabled && params_.status_switching && !confirmed_ && !step.status.global &&
        (blind || ReadThrough(best_informative, best_ref) ||
         !UniqueEstimate(scan, step.best, updated, step))) {
      step.status.global = true;  // read through, or another place fits as well: not yet local
    }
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
  const LostEvidence evidence{Marked(places_.local), Marked(places_.unreliable),
                              Marked(places_.static_scene), Marked(places_.skip),
                              step.long_percent};
  if (!blind && lost_.Observe(evidence)) {
    Respread(UpdateObservation(full, params_.update_beams));
    step.respread = true;
    measure_after_update();
  }

  // Set 7: where the robot position comes from.
  step.source = Marked(places_.from_localizer)  ? PositionSource::kLocalizer
                : Marked(places_.from_odometry) ? PositionSource::kOdometry
                : Marked(places_.from_initial)  ? PositionSource::kInitial
                                                : PositionSource::kUnknown;
  if (!params_.status_switching) step.source = PositionSource::kLocalizer;
  // A pause keeps the last scan's: the pose after it is dead reckoning from a published
  // position, as the re-registration expects.
  if (!pause) published_ = step.source == PositionSource::kLocalizer;
  switch (step.source) {
    case PositionSource::kLocalizer:
      dead_reckoning_ = step.best;
      confirmed_ = true;
      break;
    case PositionSource::kUnknown:
      dead_reckoning_.reset();
      if (confirmed_) ResetConfirmation();
      break;
    default:
      break;  // P14 / P15: keep integrating odometry from the last known position
  }
  step.position = dead_reckoning_;
  step.behaviour =
      Marked(places_.path_tracking) ? Behaviour::kPathTracking : Behaviour::kRandomMotion;
  step.samples = static_cast<int>(filter_.samples().size());
  step.marking = net_.marking().MarkedPlaces(net_.net());
  return step;
}

}  // namespace dsloc
