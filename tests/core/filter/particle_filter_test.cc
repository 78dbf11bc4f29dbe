// ParticleFilter: bad parameters, degenerate weights, best, resampling, roughening, augmented MCL.
// Source: core/filter/particle_filter.h.
#include "core/filter/particle_filter.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/filter/resampling.h"
#include "core/filter/sample_init.h"
#include "core/raycast/ray_cast_exact.h"
#include "core/status/status_measures.h"
#include "tests/support/pose_matchers.h"
#include "tests/support/synthetic_hall.h"
#include "tests/support/synthetic_scan.h"

namespace dsloc {
namespace {

// A similarity returning fixed values, for the numeric guards.
class Constant final : public Similarity {
 public:
  explicit Constant(double v) : v_(v) {}
  std::string_view name() const override { return "constant"; }
  std::vector<double> Score(const Observation&, const std::vector<Pose2>& p) const override {
    return std::vector<double>(p.size(), v_);
  }

 private:
  double v_;
};

// A similarity returning a fixed score per sample index (cycled), for the weighting rules.
class Table final : public Similarity {
 public:
  explicit Table(std::vector<double> v) : v_(std::move(v)) {}
  std::string_view name() const override { return "table"; }
  std::vector<double> Score(const Observation&, const std::vector<Pose2>& p) const override {
    std::vector<double> out(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) out[i] = v_[i % v_.size()];
    return out;
  }

 private:
  std::vector<double> v_;
};

// n samples on a line along x (0.01 m apart), equal weights.
SampleSet Line(int n) {
  SampleSet s;
  for (int i = 0; i < n; ++i) s.push_back({{0.01 * i, 0.0, 0.0}, 1.0 / n});
  return s;
}

// Parameters that never resample on their own: local count n, ESS test off.
FilterParams Keep(int n) {
  FilterParams p;
  p.counts = {n, n};
  p.resample_ess_fraction = 0.0;
  return p;
}

TEST(ParticleFilter, AdaptiveSampleCount) {
  const SampleCountParams p;
  EXPECT_EQ(AdaptiveSampleCount(91.5, 30.0, p), 1000);
  EXPECT_EQ(AdaptiveSampleCount(1.44, 30.0, p), 300);
  EXPECT_EQ(AdaptiveSampleCount(1.44, 1.0, p), 1000);  // the threshold is the caller's
}

TEST(ParticleFilter, OutOfRangeParametersAreRejected) {
  const auto rejects = [](auto change) {
    FilterParams p;
    change(p);
    EXPECT_THROW(ParticleFilter{p}, std::invalid_argument);
  };
  rejects([](FilterParams& p) { p.counts.global_samples = 0; });
  rejects([](FilterParams& p) { p.counts.local_samples = -1; });
  rejects([](FilterParams& p) { p.variance_threshold_m2 = -1.0; });
  rejects([](FilterParams& p) { p.variance_threshold_m2 = std::nan(""); });
  rejects([](FilterParams& p) { p.resample_ess_fraction = 1.5; });
  rejects([](FilterParams& p) { p.roughening_xy = -0.1; });
  rejects([](FilterParams& p) { p.roughening_theta = std::numeric_limits<double>::infinity(); });
  rejects([](FilterParams& p) { p.augmented_alpha_slow = 2.0; });
  rejects([](FilterParams& p) { p.augmented_alpha_fast = -0.5; });
  try {
    FilterParams p;
    p.resample_ess_fraction = -1.0;
    ParticleFilter f(p);
    ADD_FAILURE() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("resample_ess_fraction"));
  }
  EXPECT_NO_THROW(ParticleFilter{FilterParams{}});
}

TEST(ParticleFilter, DegenerateLikelihoodsAreGuarded) {
  ParticleFilter f(Keep(50));
  Rng rng(3);
  f.SetSamples(InitGaussian({}, 0.1, 0.1, 50, rng));
  Observation obs = MakeObservation(PaperScanGeometry());
  for (double v : {0.0, std::numeric_limits<double>::quiet_NaN(),
                   std::numeric_limits<double>::infinity(), -1.0}) {
    const UpdateResult r = f.Update(obs, Constant(v), rng);
    EXPECT_TRUE(r.degenerate) << v;
    EXPECT_FALSE(f.best().has_value()) << "a degenerate update names no best sample";
    for (const Sample& s : f.samples()) EXPECT_DOUBLE_EQ(s.weight, 1.0 / 50);
  }
  // A scan without a usable beam: RISF scores every sample 0.
  static const OccupancyGrid hall = SyntheticHall();
  static const ExactRayCaster caster(hall);
  const auto risf = MakeSimilarity("risf", MapContext{hall, caster, nullptr});
  obs.scan.ranges.assign(181, std::nan(""));
  EXPECT_TRUE(f.Update(obs, *risf, rng).degenerate);
  ParticleFilter empty;
  EXPECT_TRUE(empty.Update(obs, Constant(1.0), rng).degenerate);
  EXPECT_TRUE(empty.samples().empty());
}

TEST(ParticleFilter, WeightsAccumulateAcrossUpdates) {
  ParticleFilter f(Keep(4));
  Rng rng(4);
  f.SetSamples(Line(4));
  const Observation obs = MakeObservation(PaperScanGeometry());
  const Table scores({1.0, 2.0, 3.0, 4.0});
  EXPECT_FALSE(f.Update(obs, scores, rng).resampled);
  const UpdateResult r = f.Update(obs, scores, rng);  // eq. (1) applied twice: w_i ~ score_i^2
  EXPECT_FALSE(r.resampled);
  const double sum = 1.0 + 4.0 + 9.0 + 16.0;
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(f.samples()[static_cast<std::size_t>(i)].weight, (i + 1) * (i + 1) / sum, 1e-15);
  }
  double sq = 0.0;
  for (const Sample& s : f.samples()) sq += s.weight * s.weight;
  EXPECT_NEAR(r.effective_sample_size, 1.0 / sq, 1e-12);
}

TEST(ParticleFilter, BestIsTheFirstHighestWeightAndMovesWithTheOdometry) {
  ParticleFilter f(Keep(4));
  Rng rng(5);
  f.SetSamples(Line(4));
  EXPECT_FALSE(f.best().has_value());
  f.Update(MakeObservation(PaperScanGeometry()), Table({1.0, 3.0, 3.0, 2.0}), rng);
  ASSERT_TRUE(f.best().has_value());
  EXPECT_EQ(*f.best(), f.samples()[1].pose);  // first of the tied maxima
  const Pose2 from{1.0, 2.0, 0.3}, to = from * Pose2{0.5, 0.1, 0.2};
  f.Predict(from, to, DiffDriveNoise{0.0, 0.0, 0.0, 0.0}, rng);
  EXPECT_THAT(*f.best(), PoseNear(Pose2{0.01, 0.0, 0.0} * Pose2{0.5, 0.1, 0.2}, 1e-12, 1e-12));
  f.SetSamples(Line(4), Pose2{7.0, 8.0, 0.0});
  EXPECT_EQ(*f.best(), (Pose2{7.0, 8.0, 0.0}));
  f.SetSamples(Line(4));
  EXPECT_FALSE(f.best().has_value());
}

TEST(ParticleFilter, ResamplesWhenTheEssIsLowOrTheCountChanges) {
  FilterParams p = Keep(4);
  p.resample_ess_fraction = 0.5;
  ParticleFilter f(p);
  Rng rng(6);
  const Observation obs = MakeObservation(PaperScanGeometry());
  f.SetSamples(Line(4));
  // ESS of (1, 1, 1, 1.5) / 4.5 = 3.86 >= 2: kept.
  UpdateResult r = f.Update(obs, Table({1.0, 1.0, 1.0, 1.5}), rng);
  EXPECT_GE(r.effective_sample_size, 2.0);
  EXPECT_FALSE(r.resampled);
  // One dominant sample: ESS ~ 1 < 2: resampled to equal weights.
  r = f.Update(obs, Table({1e-6, 1e-6, 1e-6, 1.0}), rng);
  EXPECT_LT(r.effective_sample_size, 2.0);
  EXPECT_TRUE(r.resampled);
  ASSERT_EQ(f.samples().size(), 4u);
  for (const Sample& s : f.samples()) {
    EXPECT_DOUBLE_EQ(s.weight, 0.25);
    EXPECT_EQ(s.pose, Line(4)[3].pose);
  }
  // High ESS, but v(s) <= threshold asks for the local count (3 samples): resampled.
  p.counts = {8, 3};
  ParticleFilter g(p);
  g.SetSamples(Line(4));
  r = g.Update(obs, Constant(1.0), rng);
  EXPECT_TRUE(r.resampled);
  EXPECT_EQ(g.samples().size(), 3u);
  // A spread above the threshold asks for the global count.
  p.variance_threshold_m2 = 1e-6;
  ParticleFilter h(p);
  h.SetSamples(Line(4));
  EXPECT_TRUE(h.Update(obs, Constant(1.0), rng).resampled);
  EXPECT_EQ(h.samples().size(), 8u);
}

TEST(ParticleFilter, RougheningJittersResampledSamplesByTheScale) {
  FilterParams p = Keep(2000);
  p.resample_ess_fraction = 1.0;
  p.roughening_xy = 0.01;
  p.roughening_theta = 0.02;
  const Observation obs = MakeObservation(PaperScanGeometry());
  for (const double scale : {1.0, 3.0}) {
    ParticleFilter f(p);
    Rng rng(7);
    SampleSet same(2000, Sample{{1.0, 2.0, 0.5}, 1.0 / 2000});
    same.back().weight = 2.0 / 2000;  // ESS below N: resampled
    f.SetSamples(same);
    ASSERT_TRUE(f.Update(obs, Constant(1.0), rng, nullptr, scale).resampled);
    double vx = 0.0, vt = 0.0;
    for (const Sample& s : f.samples()) {
      vx += (s.pose.x - 1.0) * (s.pose.x - 1.0) / 2000;
      vt += (s.pose.theta - 0.5) * (s.pose.theta - 0.5) / 2000;
    }
    EXPECT_NEAR(std::sqrt(vx), scale * 0.01, 0.1 * scale * 0.01) << scale;
    EXPECT_NEAR(std::sqrt(vt), scale * 0.02, 0.1 * scale * 0.02) << scale;
  }
  // No roughening configured: the resampled copies stay where they were.
  FilterParams still = Keep(3);
  still.resample_ess_fraction = 1.0;
  ParticleFilter f(still);
  Rng rng(8);
  f.SetSamples(Line(3));
  ASSERT_TRUE(f.Update(obs, Table({1e-9, 1e-9, 1.0}), rng, nullptr, 5.0).resampled);
  for (const Sample& s : f.samples()) EXPECT_EQ(s.pose, Line(3)[2].pose);
}

TEST(ParticleFilter, AugmentedMclInjectsFreshSamplesWhenScoresDrop) {
  FilterParams p = Keep(100);
  p.resample_ess_fraction = 1.0;
  p.augmented_alpha_slow = 0.1;
  p.augmented_alpha_fast = 0.5;
  ParticleFilter f(p);
  Rng rng(9);
  const Observation obs = MakeObservation(PaperScanGeometry());
  const Pose2 fresh_pose{9.0, 9.0, 1.0};
  int asked = -1;
  const FreshSamples fresh = [&](int n) {
    asked = n;
    return SampleSet(static_cast<std::size_t>(n), Sample{fresh_pose, 1.0 / n});
  };
  f.SetSamples(Line(100));
  // First scores: w_slow = w_fast = the mean score (1.0 over the table), no fresh samples.
  UpdateResult r = f.Update(obs, Table({0.5, 1.5}), rng, fresh);
  EXPECT_TRUE(r.resampled);
  EXPECT_EQ(r.random_samples, 0);
  EXPECT_DOUBLE_EQ(f.w_slow(), 1.0);
  EXPECT_DOUBLE_EQ(f.w_fast(), 1.0);
  // The mean score drops to 0.1: w_slow 0.91, w_fast 0.55, floor((1 - 0.55 / 0.91) 100) = 39.
  r = f.Update(obs, Table({0.05, 0.15}), rng, fresh);
  EXPECT_TRUE(r.resampled);
  EXPECT_NEAR(f.w_slow(), 0.91, 1e-12);
  EXPECT_NEAR(f.w_fast(), 0.55, 1e-12);
  EXPECT_EQ(r.random_samples, 39);
  EXPECT_EQ(asked, 39);
  ASSERT_EQ(f.samples().size(), 100u);
  for (std::size_t i = 0; i < 100; ++i) {
    EXPECT_DOUBLE_EQ(f.samples()[i].weight, 0.01);
    EXPECT_EQ(f.samples()[i].pose == fresh_pose, i >= 61) << i;  // the tail is replaced
  }
  f.ResetScoreAverages();
  EXPECT_EQ(f.w_slow(), 0.0);
  EXPECT_EQ(f.w_fast(), 0.0);
}

// One global-localisation run in the hall with RISF; returns the particle set hash.
std::uint64_t RunOnce(std::uint64_t seed) {
  static const OccupancyGrid hall = SyntheticHall();
  static const ExactRayCaster caster(hall);
  const MapContext ctx{hall, caster, nullptr};
  const auto risf = MakeSimilarity("risf", ctx);
  Rng init = Rng::Stream(seed, "init"), motion = Rng::Stream(seed, "motion"),
      resample = Rng::Stream(seed, "resample"), sensor = Rng::Stream(seed, "sensor");
  FilterParams p;
  p.roughening_xy = 0.005;
  p.roughening_theta = 0.002;
  ParticleFilter f(p);
  f.SetSamples(InitUniformFree(hall, 1000, init));
  Pose2 truth{5.0, 12.5, 0.3}, odom = truth;
  for (int step = 0; step < 4; ++step) {
    const Pose2 next = truth * Pose2{0.2, 0.0, 0.05};
    f.Predict(odom, next, DiffDriveNoise{0.05, 0.05, 0.05, 0.05}, motion);
    truth = odom = next;
    f.Update(MakeObservation(SimulateScan(hall, truth, 0.01, sensor)), *risf, resample);
  }
  return HashSamples(f.samples());
}

TEST(ParticleFilter, SameSeedSameParticleSetHash) {
  EXPECT_EQ(RunOnce(17), RunOnce(17));
  EXPECT_NE(RunOnce(17), RunOnce(18));
}

}  // namespace
}  // namespace dsloc
