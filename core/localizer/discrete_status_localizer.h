// The discrete-status localizer: status measures -> net events t1-t8 -> the marking picks the
// update, behaviour and position source. Source: Lee & Chung (2006) Sec. III, Figs. 2-3.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/common/random.h"
#include "core/features/feature_map.h"
#include "core/localizer/localizer_params.h"
#include "core/localizer/localizer_places.h"
#include "core/localizer/lost_detector.h"
#include "core/map/occupancy_grid.h"
#include "core/petri/net_state.h"
#include "core/raycast/ray_caster.h"

namespace dsloc {

enum class SensorUpdate { kRisfAsf, kRisf, kSkip };                       // P9, P10, P11
enum class Behaviour { kPathTracking, kRandomMotion };                    // P12, P13
enum class PositionSource { kInitial, kOdometry, kLocalizer, kUnknown };  // P14..P17

struct LocalizerStep {
  StatusReport status;               // v(s), reliability, corruption, polygonal + the events
  std::vector<std::string> marking;  // marked places, in the net's order
  SensorUpdate update = SensorUpdate::kRisf;
  Behaviour behaviour = Behaviour::kRandomMotion;
  PositionSource source = PositionSource::kUnknown;
  std::optional<Pose2> position;  // the robot position the net publishes (none when P17)
  Pose2 best;                     // the estimate: the highest-weight sample's neighbourhood mean
  int samples = 0;
  bool respread = false;      // the lost detector spread the samples again
  double long_percent = 0.0;  // beams reading > 10 % longer than the best sample predicts
  // The ambiguity check of a converged, not yet published estimate: the best rival's score over
  // the estimate's own (NaN: checked, no rival); none when not checked on this scan.
  std::optional<double> rival_ratio;
  bool re_registered = false;  // the estimate was matched again in a window around it
};

class DiscreteStatusLocalizer {
 public:
  // `net`/`initial` is the localization net (core/io LoadLocalizationNet() gives the built-in
  // one). Without `initial_pose` the samples start uniform over free space (P17); with it they
  // start around it and t14 (InitialPose) puts the position token in P14. Throws
  // std::invalid_argument naming a place or event of localization_net.h the net lacks, or an
  // out-of-range filter or lost-detector parameter.
  DiscreteStatusLocalizer(const OccupancyGrid& map, std::optional<FeatureMap> features,
                          PetriNet net, Marking initial, const LocalizerParams& params,
                          std::uint64_t seed, std::optional<Pose2> initial_pose = std::nullopt);
  ~DiscreteStatusLocalizer();

  // One laser update with the odometry pose (odom frame) taken at the scan's time.
  LocalizerStep Update(const Pose2& odometry, const LaserScan& scan);

  const SampleSet& samples() const { return filter_.samples(); }
  const NetState& net() const { return net_; }
  const LocalizerParams& params() const { return params_; }
  // The reference ranges of `base` for every beam of `scan` (for corruption flags in renders).
  std::vector<double> ReferenceRanges(const Pose2& base, const LaserScan& scan) const;

 private:
  bool Marked(int place) const { return net_.marking()[place] > 0; }
  void FireSituation(std::string_view yes, std::string_view no, bool condition);
  SampleSet Spread(int n, const Observation& obs);
  void Respread(const Observation& obs);
  bool DueForUpdate(const Pose2& odometry) const;
  bool UniqueEstimate(const LaserScan& scan, const Pose2& estimate, bool updated,
                      LocalizerStep& step);
  // Augmented MCL's source of random samples for this update: Spread, or none while the net
  // tracks (P5 and P7). `obs` must outlive the update.
  FreshSamples RandomSamples(const Observation& obs);
  // More than ambiguity.max_long_percent of the informative beams read longer than the map
  // allows at the estimate (reference ranges `ref`): not a convergence to confirm.
  bool ReadThrough(const LaserScan& informative, const std::vector<double>& ref) const;
  const GlobalScanMatcher& Matcher();  // built at its first use
  // The dead-reckoning pose matched again (`moved`: the odometry increment since the last
  // scan, `at_from`: the map's ranges at that pose); the corruption ratio at the new pose when
  // the match was taken, none otherwise.
  std::optional<double> ReRegister(const LaserScan& scan, const Pose2& moved,
                                   const std::vector<double>& at_from);
  // The samples (and the filter's best sample) moved rigidly so that `from` lands on `to`.
  void CarrySamples(const Pose2& from, const Pose2& to);
  // Beyond the paper (core/localizer/estimate_refinement.h): `pose` matched with the scan on the
  // map's distance field, with the reference ranges there and the scan's informative beams
  // against them; none without estimate refinement.
  struct Refinement {
    Pose2 pose;
    std::vector<double> ranges;
    LaserScan informative;
  };
  std::optional<Refinement> Refined(const LaserScan& scan, const Pose2& pose) const;
  // `pose` with the map's reference ranges there and the scan's informative beams against them.
  Refinement RangesAt(const LaserScan& scan, const Pose2& pose) const;
  // The estimate after the update matched with the scan, taken (the samples carried with it)
  // when more reliable; then, when it lies outside the refinement's window around the
  // prediction of a published scan and the prediction is at least as reliable, the prediction.
  Refinement RefineEstimate(const LaserScan& scan, Refinement estimate,
                            const std::optional<Refinement>& prediction);
  void ResetConfirmation();  // a new search: nothing confirmed, no check counted
  bool Confirmable() const;  // the checks in a row have reached confirmations and evidence

  OccupancyGrid map_;
  std::optional<FeatureMap> features_;
  LocalizerParams params_;
  std::unique_ptr<RayCaster> caster_;        // for the filter update (many poses)
  std::unique_ptr<RayCaster> exact_caster_;  // for the status measures (one or two poses)
  std::unique_ptr<Similarity> risf_;
  std::unique_ptr<Similarity> risf_asf_;
  NetState net_;
  LocalizerPlaces places_;  // the places read, resolved once
  ParticleFilter filter_;
  LostDetector lost_;
  Rng motion_rng_;
  Rng resample_rng_;
  Rng init_rng_;
  std::optional<Pose2> last_odometry_;
  std::optional<Pose2> dead_reckoning_;  // map frame, from the last known position + odometry
  bool published_ = false;  // the last scan with beams published the localizer's pose (P16)
  int scans_since_dynamic_ = 1 << 30;  // scans since the scene last counted as dynamic (t4)
  int scans_since_fault_ = 1 << 30;    // scans since a re-registration was taken or a pause
  double blind_travel_ = 0.0;          // m of odometry since the first of the blind scans in a row
  bool spread_pending_ = false;        // a global start whose first update draws from the scan
  std::optional<Pose2> updated_at_odometry_;  // odometry at the last filter update
  int scans_since_update_ = 0;
  // The ambiguity check (built at its first use): whether the position has been published since
  // the last global start or respread, and whether a check has run since.
  std::unique_ptr<GlobalScanMatcher> matcher_;
  std::unique_ptr<EstimateRefiner> refiner_;  // when params.refinement.enabled
  Rng rival_rng_;
  bool confirmed_ = false;
  bool checked_ = false;
  int unique_streak_ = 0;  // consecutive checks in which the estimate beat every rival
  double evidence_ = 0.0;  // their summed margins
};

// The filter's parameters as the localizer configures them (the filter's variance threshold is
// the status threshold thresholds.variance_m2).
FilterParams FilterParamsOf(const LocalizerParams& p);

const char* ToString(SensorUpdate u);
const char* ToString(Behaviour b);
const char* ToString(PositionSource s);

}  // namespace dsloc
