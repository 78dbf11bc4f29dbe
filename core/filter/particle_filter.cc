// The sample-based filter of eq. (1) and the resampling cycle around it.
// Source: Lee & Chung (2006) Sec. II-A, III-C; Thrun et al., Probabilistic Robotics Tables 4.4, 8.2
// (MCL), 8.3 (Augmented MCL); Gordon et al. (1993) roughening.
#include "core/filter/particle_filter.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/common/weights.h"
#include "core/filter/resampling.h"
#include "core/filter/sample_variance.h"

namespace dsloc {
namespace {

void Require(bool ok, const char* field, const char* range) {
  if (!ok) {
    throw std::invalid_argument(std::string("FilterParams: ") + field + " must be " + range);
  }
}

bool Within(double v, double lo, double hi) { return v >= lo && v <= hi; }  // false for NaN

}  // namespace

int AdaptiveSampleCount(double variance_m2, double threshold_m2, const SampleCountParams& p) {
  return variance_m2 > threshold_m2 ? p.global_samples : p.local_samples;
}

void ValidateFilterParams(const FilterParams& p) {
  Require(p.counts.global_samples >= 1, "counts.global_samples", ">= 1");
  Require(p.counts.local_samples >= 1, "counts.local_samples", ">= 1");
  Require(p.variance_threshold_m2 >= 0.0, "variance_threshold_m2", ">= 0");
  Require(Within(p.resample_ess_fraction, 0.0, 1.0), "resample_ess_fraction", "in [0, 1]");
  Require(p.roughening_xy >= 0.0 && std::isfinite(p.roughening_xy), "roughening_xy",
          "finite and >= 0");
  Require(p.roughening_theta >= 0.0 && std::isfinite(p.roughening_theta), "roughening_theta",
          "finite and >= 0");
  Require(Within(p.augmented_alpha_slow, 0.0, 1.0), "augmented_alpha_slow", "in [0, 1]");
  Require(Within(p.augmented_alpha_fast, 0.0, 1.0), "augmented_alpha_fast", "in [0, 1]");
}

ParticleFilter::ParticleFilter(FilterParams p) : p_(p) { ValidateFilterParams(p_); }

void ParticleFilter::SetSamples(SampleSet samples, std::optional<Pose2> best) {
  samples_ = std::move(samples);
  best_ = best;
}

void ParticleFilter::Predict(const Pose2& odom_prev, const Pose2& odom_now,
                             const MotionModel& model, Rng& rng) {
  for (Sample& s : samples_) s.pose = SampleMotion(s.pose, odom_prev, odom_now, model, rng);
  if (best_) best_ = *best_ * Between(odom_prev, odom_now);
}

// PR Table 8.3: w_avg is the mean score; w_slow and w_fast follow it at two rates.
void ParticleFilter::UpdateScoreAverages(const std::vector<double>& scores) {
  if (p_.augmented_alpha_slow <= 0.0 || p_.augmented_alpha_fast <= 0.0) return;
  double mean_score = 0.0;
  for (double v : scores) mean_score += std::isfinite(v) && v > 0.0 ? v : 0.0;
  mean_score /= static_cast<double>(std::max<std::size_t>(1, scores.size()));
  w_slow_ =
      w_slow_ == 0.0 ? mean_score : w_slow_ + p_.augmented_alpha_slow * (mean_score - w_slow_);
  w_fast_ =
      w_fast_ == 0.0 ? mean_score : w_fast_ + p_.augmented_alpha_fast * (mean_score - w_fast_);
}

// PR Table 8.3: max(0, 1 - w_fast / w_slow) of the resampled set is drawn anew.
int ParticleFilter::RandomSampleCount() const {
  const bool augmented = p_.augmented_alpha_slow > 0.0 && p_.augmented_alpha_fast > 0.0;
  const double fraction = augmented && w_slow_ > 0.0 ? std::max(0.0, 1.0 - w_fast_ / w_slow_) : 0.0;
  return static_cast<int>(std::floor(fraction * static_cast<double>(samples_.size())));
}

void ParticleFilter::Roughen(double scale, Rng& rng) {
  if (p_.roughening_xy <= 0.0 && p_.roughening_theta <= 0.0) return;
  const double sd_xy = scale * p_.roughening_xy, sd_theta = scale * p_.roughening_theta;
  for (Sample& q : samples_) {
    q.pose = {q.pose.x + rng.Normal(0.0, sd_xy), q.pose.y + rng.Normal(0.0, sd_xy),
              NormalizeAngle(q.pose.theta + rng.Normal(0.0, sd_theta))};
  }
}

UpdateResult ParticleFilter::Update(const Observation& obs, const Similarity& similarity, Rng& rng,
                                    const FreshSamples& fresh, double roughening_scale) {
  UpdateResult result;
  if (samples_.empty()) {
    result.degenerate = true;  // no weight at all
    return result;
  }
  std::vector<double> likelihood = similarity.Score(obs, SensorPoses());  // p(o | s_i, m)
  UpdateScoreAverages(likelihood);
  for (std::size_t i = 0; i < samples_.size(); ++i) likelihood[i] *= samples_[i].weight;
  const NormalizedWeights w = Normalize(likelihood);  // eq. (1): w_i <- eta w_i p(o | s_i, m)
  result.degenerate = w.degenerate;
  if (!w.degenerate) {
    const auto top = std::max_element(w.weights.begin(), w.weights.end());  // first on ties
    best_ = samples_[static_cast<std::size_t>(top - w.weights.begin())].pose;
  }
  for (std::size_t i = 0; i < samples_.size(); ++i) samples_[i].weight = w.weights[i];
  result.effective_sample_size = EffectiveSampleSize(w.weights);

  const double n = static_cast<double>(samples_.size());
  const int wanted =
      AdaptiveSampleCount(SampleVariance(samples_), p_.variance_threshold_m2, p_.counts);
  if (result.effective_sample_size >= p_.resample_ess_fraction * n &&
      wanted == static_cast<int>(samples_.size())) {
    return result;
  }
  samples_ = LowVarianceResample(samples_, wanted, rng);
  result.resampled = true;
  result.random_samples = fresh ? RandomSampleCount() : 0;
  if (result.random_samples > 0) {
    const SampleSet drawn = fresh(result.random_samples);
    if (drawn.size() != static_cast<std::size_t>(result.random_samples)) {
      throw std::logic_error("ParticleFilter::Update: fresh samples drew " +
                             std::to_string(drawn.size()) + " of " +
                             std::to_string(result.random_samples));
    }
    std::copy(drawn.begin(), drawn.end(), samples_.end() - result.random_samples);
    for (Sample& q : samples_) q.weight = 1.0 / static_cast<double>(samples_.size());
  }
  Roughen(roughening_scale, rng);
  return result;
}

const std::vector<Pose2>& ParticleFilter::SensorPoses() const {
  sensor_poses_.resize(samples_.size());
  for (std::size_t i = 0; i < samples_.size(); ++i) sensor_poses_[i] = SensorPose(samples_[i].pose);
  return sensor_poses_;
}

}  // namespace dsloc
