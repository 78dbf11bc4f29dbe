// Tests of the mode sample: density decides once weights are equal, weight decides otherwise.
// Source: core/filter/sample_mode.h; sample sets built inline.
#include "core/filter/sample_mode.h"

#include <gtest/gtest.h>

#include "tests/support/pose_matchers.h"

namespace dsloc {
namespace {

SampleSet TwoClusters(int first, int second, double w_first, double w_second) {
  SampleSet s;
  for (int i = 0; i < first; ++i) s.push_back({{1.0 + 0.01 * i, 1.0, 0.1}, w_first});
  for (int i = 0; i < second; ++i) s.push_back({{8.0 + 0.01 * i, 3.0, -2.0}, w_second});
  return s;
}

TEST(ModeSample, AfterResamplingTheDenserClusterWinsNotTheFirstSample) {
  // Equal weights (as after resampling): 30 samples at (1, 1), 70 at (8, 3).
  const SampleSet s = TwoClusters(30, 70, 0.01, 0.01);
  EXPECT_THAT(ModeSample(s), PoseNear(Pose2{8.0, 3.0, -2.0}, 0.5, 0.1));
}

TEST(ModeSample, WeightedSetsFollowTheWeightMass) {
  // 30 samples carrying 3/4 of the weight beat 70 carrying 1/4.
  const SampleSet s = TwoClusters(30, 70, 0.025, 0.25 / 70);
  EXPECT_THAT(ModeSample(s), PoseNear(Pose2{1.0, 1.0, 0.1}, 0.5, 0.1));
}

TEST(ModeSample, WithinTheWinningCellTheHeaviestSample) {
  SampleSet s = TwoClusters(5, 0, 0.1, 0.0);
  s[3].weight = 0.5;
  EXPECT_EQ(ModeSample(s), s[3].pose);
}

TEST(ModeEstimate, WeightedMeanOfTheSamplesNearTheBestOne) {
  // Two samples near the best pose (weights 3 and 1) and a far one that must not pull the mean.
  const SampleSet s = {{{1.0, 1.0, 0.1}, 0.3}, {{1.4, 1.0, 0.1}, 0.1}, {{5.0, 5.0, 0.1}, 0.6}};
  EXPECT_THAT(ModeEstimate(s, {1.0, 1.0, 0.1}), PoseNear(Pose2{1.1, 1.0, 0.1}, 1e-9, 1e-9));
  // No sample within 0.5 m / 0.35 rad: the best pose itself.
  EXPECT_THAT(ModeEstimate(s, {1.0, 1.0, 2.0}), PoseNear(Pose2{1.0, 1.0, 2.0}, 1e-12, 1e-12));
}

}  // namespace
}  // namespace dsloc
