// Named similarities peak at the true pose; RISF's sum, ASF's heading, no underflow, name lookup.
// Source: core/sensor_model/similarity.h.
#include "core/sensor_model/similarity.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numbers>

#include "core/raycast/ray_cast_exact.h"
#include "tests/support/pose_matchers.h"
#include "tests/support/synthetic_hall.h"
#include "tests/support/synthetic_scan.h"

namespace dsloc {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Offsets around the truth on a 0.1 m / 0.05 rad lattice; returns the best-scoring pose.
Pose2 BestOnLattice(const Similarity& sim, const Observation& obs, const Pose2& truth) {
  std::vector<Pose2> poses;
  for (int i = -3; i <= 3; ++i) {
    for (int j = -3; j <= 3; ++j) {
      for (int k = -2; k <= 2; ++k) {
        poses.push_back({truth.x + 0.1 * i, truth.y + 0.1 * j, truth.theta + 0.05 * k});
      }
    }
  }
  const std::vector<double> s = sim.Score(obs, poses);
  return poses[static_cast<std::size_t>(std::max_element(s.begin(), s.end()) - s.begin())];
}

class SimilarityTest : public ::testing::Test {
 protected:
  OccupancyGrid hall_ = SyntheticHall();
  ExactRayCaster caster_{hall_};
  FeatureMap features_ = ExtractFeatureMap(hall_);
  MapContext ctx_{hall_, caster_, &features_};
  Pose2 truth_{5.0, 12.5, 0.3};
  Observation Observe(double noise) {
    Rng rng(5);
    return MakeObservation(SimulateScan(hall_, truth_, noise, rng));
  }
};

// RISF and the beam model peak exactly on the lattice point of the truth. RISF+ASF and the
// likelihood field peak within one lattice step (the field is blurred by sigma 0.2 m; the ASF
// term sees walls only through 0.05 m Hough bins). The ASF alone does not fix the position along
// long walls (measured 0.32 m off here), which is why the paper pairs it with RISF; its
// orientation is tested below.
TEST_F(SimilarityTest, EveryNamedSimilarityPeaksAtTheTruePose) {
  const Observation obs = Observe(0.01);
  struct Case {
    const char* name;
    double metres;
  };
  for (const Case c : {Case{"risf", 1e-9}, Case{"beam_product", 1e-9}, Case{"risf+asf", 0.1 + 1e-9},
                       Case{"likelihood_field", 0.1 + 1e-9}}) {
    const auto sim = MakeSimilarity(c.name, ctx_);
    EXPECT_EQ(sim->name(), c.name);
    EXPECT_THAT(BestOnLattice(*sim, obs, truth_), PoseNear(truth_, c.metres, 1e-9)) << c.name;
  }
}

TEST_F(SimilarityTest, RisfIsASumOfInverseRangeDifferences) {
  LaserScan scan = PaperScanGeometry();
  scan.ranges = caster_.Scan(truth_, FanOf(scan));
  const Observation obs = MakeObservation(scan);
  const auto risf = MakeSimilarity("risf", ctx_);
  // Perfect match: every beam contributes 1 / floor (0.05 m), no-return beams included.
  EXPECT_NEAR(risf->Score(obs, {truth_})[0], 181 / 0.05, 1e-6);
  // One beam 1 m too long contributes 1 instead of 20.
  Observation off = obs;
  off.scan.ranges[90] += 1.0;
  EXPECT_NEAR(risf->Score(off, {truth_})[0], 180 / 0.05 + 1.0, 1e-6);
  // NaN readings are skipped.
  off.scan.ranges[90] = std::nan("");
  EXPECT_NEAR(risf->Score(off, {truth_})[0], 180 / 0.05, 1e-6);
}

TEST_F(SimilarityTest, AsfRecoversOrientationWithinOneDegree) {
  const Observation obs = Observe(0.01);
  ASSERT_FALSE(obs.lines.empty());
  const auto asf = MakeSimilarity("asf", ctx_);
  std::vector<Pose2> poses;
  for (int k = -100; k <= 100; ++k)
    poses.push_back({truth_.x, truth_.y, truth_.theta + 0.1 * k * kDeg});
  const std::vector<double> s = asf->Score(obs, poses);
  const Pose2 best =
      poses[static_cast<std::size_t>(std::max_element(s.begin(), s.end()) - s.begin())];
  EXPECT_LE(AngleDistance(best.theta, truth_.theta), 1.0 * kDeg);
}

TEST_F(SimilarityTest, AsfWithoutScanLinesIsUninformative) {
  LaserScan scan = PaperScanGeometry();  // all no-return: no Hough lines
  const auto asf = MakeSimilarity("asf", ctx_);
  const std::vector<double> s = asf->Score(MakeObservation(scan), {truth_, {1, 1, 0}});
  EXPECT_EQ(s[0], 1.0);
  EXPECT_EQ(s[1], 1.0);
}

TEST_F(SimilarityTest, BeamProductDoesNotUnderflowFarFromTheTruth) {
  const Observation obs = Observe(0.01);
  const auto beam = MakeSimilarity("beam_product", ctx_);
  const std::vector<double> s = beam->Score(obs, {{2.0, 30.0, -2.0}, {8.0, 3.0, 1.0}});
  for (double x : s) EXPECT_TRUE(std::isfinite(x) && x >= 0.0);
  EXPECT_DOUBLE_EQ(std::max(s[0], s[1]), 1.0);
}

TEST_F(SimilarityTest, SelectionByName) {
  EXPECT_THROW(MakeSimilarity("risff", ctx_), std::invalid_argument);
  const MapContext no_features{hall_, caster_, nullptr};
  EXPECT_THROW(MakeSimilarity("asf", no_features), std::invalid_argument);
  EXPECT_THROW(MakeSimilarity("risf+asf", no_features), std::invalid_argument);
  EXPECT_NO_THROW(MakeSimilarity("risf", no_features));
}

}  // namespace
}  // namespace dsloc
