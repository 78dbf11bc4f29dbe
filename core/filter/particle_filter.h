// The sample-based filter of eq. (1): prediction, weighting, best sample, resampling, roughening.
// Source: Lee & Chung (2006) Sec. II-A, III-C/D; Thrun et al., PR Tables 4.4, 8.2, 8.3.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "core/filter/motion_model.h"
#include "core/filter/sample_set.h"
#include "core/sensor_model/similarity.h"

namespace dsloc {

// Many samples while global, fewer while tracking (Sec. III-C: "the number of samples can be
// adaptively changed according to the sample's distribution").
struct SampleCountParams {
  int global_samples = 1000;  // the paper starts with 1000
  int local_samples = 300;    // dsloc choice for local tracking
};

// global_samples if v(s) > threshold_m2 (eq. (7)), else local_samples.
int AdaptiveSampleCount(double variance_m2, double threshold_m2, const SampleCountParams& p);

struct FilterParams {
  SampleCountParams counts;
  Pose2 laser_in_base;                  // laser mount in the robot (base_link) frame
  double variance_threshold_m2 = 30.0;  // eq. (7): the status threshold between the two counts
  // Resample when the effective sample size falls below this fraction of N (or the adaptive
  // count changes); 1 resamples at every update.
  double resample_ess_fraction = 0.5;
  double roughening_xy = 0.0;     // m, N(0, sd^2) jitter after resampling; 0 disables
  double roughening_theta = 0.0;  // rad
  // Augmented MCL's score averages (PR Table 8.3); both > 0 enables the random samples.
  double augmented_alpha_slow = 0.0;
  double augmented_alpha_fast = 0.0;
};

// Throws std::invalid_argument naming the first out-of-range field.
void ValidateFilterParams(const FilterParams& p);

struct UpdateResult {
  // Every combined weight was 0/NaN/inf (or there is no sample): weights uniform, best kept.
  bool degenerate = false;
  double effective_sample_size = 0.0;  // 1 / sum(w^2) of the new weights, before resampling
  bool resampled = false;
  int random_samples = 0;  // Augmented MCL's fresh samples at the end of the resampled set
};

// Draws n fresh samples for Augmented MCL's random-sample injection.
using FreshSamples = std::function<SampleSet(int n)>;

class ParticleFilter {
 public:
  // Throws std::invalid_argument (ValidateFilterParams).
  explicit ParticleFilter(FilterParams p = {});

  // A new sample set; `best` is its best sample when known (none: no weighting yet).
  void SetSamples(SampleSet samples, std::optional<Pose2> best = std::nullopt);
  const SampleSet& samples() const { return samples_; }
  const FilterParams& params() const { return p_; }

  // Prediction: every sample, and the best sample, moved by the odometry increment.
  void Predict(const Pose2& odom_prev, const Pose2& odom_now, const MotionModel& model, Rng& rng);

  // One update of eq. (1) with the resampling that follows it:
  //  1. w_i <- eta w_i p(o | s_i, m) (recursive: weights accumulate between resamplings);
  //  2. the best sample := the highest new weight (the first on ties) unless degenerate;
  //  3. Augmented MCL: w_slow, w_fast follow the mean score;
  //  4. unless ESS >= resample_ess_fraction N and the adaptive count is unchanged: low-variance
  //     resampling to AdaptiveSampleCount(v(s)) with `rng`, then max(0, 1 - w_fast / w_slow) N
  //     samples from `fresh` replace the tail (weights 1/N), then roughening with `rng` by
  //     roughening_scale times the configured jitter.
  UpdateResult Update(const Observation& obs, const Similarity& similarity, Rng& rng,
                      const FreshSamples& fresh = nullptr, double roughening_scale = 1.0);

  // The highest-weight sample of the last weighting, moved by the odometry since (after
  // resampling every weight is equal, so the current weights cannot name it); none before the
  // first weighting of a set.
  const std::optional<Pose2>& best() const { return best_; }
  // Augmented MCL's averages back to "no score seen" (a new global search).
  void ResetScoreAverages() { w_slow_ = w_fast_ = 0.0; }
  // The short-term average restarts from the long-term one: no random samples until new scores
  // fall below the usual level again.
  void ForgetRecentScores() { w_fast_ = w_slow_; }
  double w_slow() const { return w_slow_; }
  double w_fast() const { return w_fast_; }

  // Sensor poses of all samples (sample pose composed with the laser mount).
  const std::vector<Pose2>& SensorPoses() const;
  Pose2 SensorPose(const Pose2& base) const { return base * p_.laser_in_base; }

 private:
  void UpdateScoreAverages(const std::vector<double>& scores);
  int RandomSampleCount() const;
  void Roughen(double scale, Rng& rng);

  FilterParams p_;
  SampleSet samples_;
  std::optional<Pose2> best_;
  double w_slow_ = 0.0, w_fast_ = 0.0;
  mutable std::vector<Pose2> sensor_poses_;  // reused buffer of SensorPoses()
};

}  // namespace dsloc
