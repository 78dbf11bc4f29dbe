// The sample-based filter of eq. (1).
// Source: Lee & Chung (2006) Sec. II-A and III-C; Thrun et al., Probabilistic Robotics Table 8.2.
#include "core/filter/particle_filter.h"

#include "core/filter/resampling.h"
#include "core/filter/sample_variance.h"

namespace dsloc {

int AdaptiveSampleCount(double variance_m2, const SampleCountParams& p) {
  return variance_m2 > p.variance_m2 ? p.global_samples : p.local_samples;
}

void ParticleFilter::Predict(const Pose2& odom_prev, const Pose2& odom_now,
                             const MotionModel& model, Rng& rng) {
  samples_ = dsloc::Predict(samples_, odom_prev, odom_now, model, rng);
}

UpdateResult ParticleFilter::Update(const Observation& obs, const Similarity& similarity) {
  if (samples_.empty()) return {true, 0.0};
  bool usable = false;
  for (std::size_t j = 0; j < obs.scan.ranges.size(); ++j) {
    usable = usable || obs.scan.IsValid(j) || obs.scan.ranges[j] == kNoReturn;
  }
  NormalizedWeights w;
  if (usable) {
    w = Normalize(similarity.Score(obs, SensorPoses()));  // eta of eq. (1)
  } else {
    w = Normalize(std::vector<double>(samples_.size(), 0.0));
  }
  for (std::size_t i = 0; i < samples_.size(); ++i) samples_[i].weight = w.weights[i];
  return {w.degenerate, EffectiveSampleSize(w.weights)};
}

void ParticleFilter::Resample(Rng& rng) {
  if (samples_.empty()) return;
  const int n = AdaptiveSampleCount(SampleVariance(samples_), p_.counts);
  samples_ = LowVarianceResample(samples_, n, rng);
}

Sample ParticleFilter::Best() const {
  Sample best;
  best.weight = -1.0;
  for (const Sample& s : samples_) {
    if (s.weight > best.weight) best = s;
  }
  return best;
}

std::vector<Pose2> ParticleFilter::SensorPoses() const {
  std::vector<Pose2> out;
  out.reserve(samples_.size());
  for (const Sample& s : samples_) out.push_back(SensorPose(s.pose));
  return out;
}

}  // namespace dsloc
