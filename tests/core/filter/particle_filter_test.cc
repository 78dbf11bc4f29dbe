#include "core/filter/particle_filter.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <limits>

#include "core/raycast/ray_cast_exact.h"
#include "core/filter/resampling.h"
#include "core/filter/sample_init.h"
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

TEST(SampleInit, UniformSamplesLieInFreeSpace) {
  const OccupancyGrid g = SyntheticHall();
  Rng rng(1);
  const SampleSet s = InitUniformFree(g, 1000, rng);
  ASSERT_EQ(s.size(), 1000u);
  for (const Sample& x : s)
    EXPECT_EQ(g.AtOrUnknown(g.WorldToCell(x.pose.Translation())), Cell::kFree);
  EXPECT_GT(SampleVariance(s), 30.0);  // spread over the 10 m x 35 m hall: global
  EXPECT_THROW(InitUniformFree(OccupancyGrid(3, 3, 1.0), 10, rng), std::invalid_argument);
}

TEST(SampleInit, GaussianMoments) {
  Rng rng(2);
  const SampleSet s = InitGaussian({1.0, -2.0, 0.5}, 0.3, 0.1, 20000, rng);
  double mx = 0, vx = 0;
  for (const Sample& x : s) mx += x.pose.x / 20000;
  for (const Sample& x : s) vx += (x.pose.x - mx) * (x.pose.x - mx) / 20000;
  EXPECT_NEAR(mx, 1.0, 0.01);
  EXPECT_NEAR(vx, 0.09, 0.004);
  EXPECT_NEAR(SampleVariance(s), 2 * 0.09, 0.008);
}

TEST(ParticleFilter, AdaptiveSampleCount) {
  const SampleCountParams p;
  EXPECT_EQ(AdaptiveSampleCount(91.5, p), 1000);
  EXPECT_EQ(AdaptiveSampleCount(1.44, p), 300);
}

TEST(ParticleFilter, DegenerateLikelihoodsAndEmptyScansAreGuarded) {
  ParticleFilter f;
  Rng rng(3);
  f.SetSamples(InitGaussian({}, 0.1, 0.1, 50, rng));
  Observation obs = MakeObservation(PaperScanGeometry());
  for (double v : {0.0, std::numeric_limits<double>::quiet_NaN(),
                   std::numeric_limits<double>::infinity(), -1.0}) {
    const UpdateResult r = f.Update(obs, Constant(v));
    EXPECT_TRUE(r.degenerate) << v;
    for (const Sample& s : f.samples()) EXPECT_DOUBLE_EQ(s.weight, 1.0 / 50);
  }
  obs.scan.ranges.assign(181, std::nan(""));  // no usable beam at all
  EXPECT_TRUE(f.Update(obs, Constant(1.0)).degenerate);
  obs.scan.ranges.clear();
  EXPECT_TRUE(f.Update(obs, Constant(1.0)).degenerate);
  f.Resample(rng);
  EXPECT_EQ(f.samples().size(), 300u);  // local: v(s) small
  ParticleFilter empty;
  EXPECT_TRUE(empty.Update(obs, Constant(1.0)).degenerate);
  empty.Resample(rng);
  EXPECT_TRUE(empty.samples().empty());
}

// One global-localisation run in the hall with RISF; returns the particle set hash.
std::uint64_t RunOnce(std::uint64_t seed) {
  static const OccupancyGrid hall = SyntheticHall();
  static const ExactRayCaster caster(hall);
  const MapContext ctx{hall, caster, nullptr};
  const auto risf = MakeSimilarity("risf", ctx);
  Rng init = Rng::Stream(seed, "init"), motion = Rng::Stream(seed, "motion"),
      resample = Rng::Stream(seed, "resample"), sensor = Rng::Stream(seed, "sensor");
  ParticleFilter f;
  f.SetSamples(InitUniformFree(hall, 1000, init));
  Pose2 truth{5.0, 12.5, 0.3}, odom = truth;
  for (int step = 0; step < 4; ++step) {
    const Pose2 next = truth * Pose2{0.2, 0.0, 0.05};
    f.Predict(odom, next, DiffDriveNoise{0.05, 0.05, 0.05, 0.05}, motion);
    truth = odom = next;
    f.Update(MakeObservation(SimulateScan(hall, truth, 0.01, sensor)), *risf);
    f.Resample(resample);
  }
  return HashSamples(f.samples());
}

TEST(ParticleFilter, SameSeedSameParticleSetHash) {
  EXPECT_EQ(RunOnce(17), RunOnce(17));
  EXPECT_NE(RunOnce(17), RunOnce(18));
}

}  // namespace
}  // namespace dsloc
