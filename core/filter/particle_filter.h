// The sample-based filter of eq. (1): prediction by odometry, update by a similarity function,
// normalisation, low-variance resampling and an adaptive sample count.
// Source: Lee & Chung (2006) Sec. II-A and III-C; Thrun et al., Probabilistic Robotics ch. 8.
#pragma once

#include "core/filter/motion_model.h"
#include "core/filter/sample_set.h"
#include "core/sensor_model/similarity.h"

namespace dsloc {

// Many samples while global, fewer while tracking (Sec. III-C: "the number of samples can be
// adaptively changed according to the sample's distribution").
struct SampleCountParams {
  int global_samples = 1000;  // the paper starts with 1000
  int local_samples = 300;    // dsloc choice for local tracking
  double variance_m2 = 30.0;  // eq. (7) threshold separating the two
};

// global_samples if v(s) > variance_m2, else local_samples.
int AdaptiveSampleCount(double variance_m2, const SampleCountParams& p);

struct FilterParams {
  SampleCountParams counts;
  Pose2 laser_in_base;  // laser mount in the robot (base_link) frame
};

struct UpdateResult {
  bool degenerate = false;  // every likelihood was 0/NaN/inf or the scan had no usable beam
  double effective_sample_size = 0.0;
};

class ParticleFilter {
 public:
  explicit ParticleFilter(FilterParams p = {}) : p_(p) {}

  void SetSamples(SampleSet samples) { samples_ = std::move(samples); }
  const SampleSet& samples() const { return samples_; }
  const FilterParams& params() const { return p_; }

  // Prediction: every sample moved by the odometry increment.
  void Predict(const Pose2& odom_prev, const Pose2& odom_now, const MotionModel& model, Rng& rng);
  // Update: w_i = eta * p(o | s_i, m) (eq. (1)). A degenerate update leaves uniform weights.
  UpdateResult Update(const Observation& obs, const Similarity& similarity);
  // Low-variance resampling to AdaptiveSampleCount(v(s)) samples.
  void Resample(Rng& rng);

  // The sample with the highest weight (the paper's estimate); the first one on ties.
  Sample Best() const;
  // Sensor poses of all samples (sample pose composed with the laser mount).
  std::vector<Pose2> SensorPoses() const;
  Pose2 SensorPose(const Pose2& base) const { return base * p_.laser_in_base; }

 private:
  FilterParams p_;
  SampleSet samples_;
};

}  // namespace dsloc
