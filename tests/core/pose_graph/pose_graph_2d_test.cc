// Tests of the 2D pose graph: a loop closure removes the drift of biased steps, a wrong robust
// closure pulls little, bad constraints are refused, and a solve repeats exactly.
// Source: core/pose_graph/pose_graph_2d.h; trajectories built inline.
#include "core/pose_graph/pose_graph_2d.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

#include "tests/support/pose_matchers.h"

namespace dsloc {
namespace {

// A 10 m square driven in 1 m steps, turning left by 90 degrees at each corner.
std::vector<Pose2> Square() {
  std::vector<Pose2> out{{0.0, 0.0, 0.0}};
  for (int i = 1; i <= 40; ++i) {
    const Pose2 step{1.0, 0.0, i % 10 == 0 ? M_PI / 2 : 0.0};
    out.push_back(out.back() * step);
  }
  return out;
}

// Consecutive poses joined by the true steps with a heading bias per step (odometry drift).
std::vector<PoseConstraint> DriftingSteps(const std::vector<Pose2>& truth, double bias) {
  std::vector<PoseConstraint> out;
  for (std::size_t i = 1; i < truth.size(); ++i) {
    Pose2 z = Between(truth[i - 1], truth[i]);
    z.theta = NormalizeAngle(z.theta + bias);
    out.push_back({static_cast<int>(i - 1), static_cast<int>(i), z, 0.05, 0.01, false});
  }
  return out;
}

std::vector<Pose2> Chain(const std::vector<PoseConstraint>& steps) {
  std::vector<Pose2> out{{0.0, 0.0, 0.0}};
  for (const PoseConstraint& c : steps) out.push_back(out.back() * c.relative);
  return out;
}

double WorstError(const std::vector<Pose2>& a, const std::vector<Pose2>& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, Distance(a[i], b[i]));
  return worst;
}

TEST(OptimizePoseGraph, ALoopClosureRemovesTheDriftOfBiasedSteps) {
  const std::vector<Pose2> truth = Square();
  std::vector<PoseConstraint> cs = DriftingSteps(truth, 0.01);
  const std::vector<Pose2> initial = Chain(cs);
  ASSERT_GT(WorstError(initial, truth), 2.0);  // 0.4 rad of drift over the square
  cs.push_back({0, 40, Between(truth[0], truth[40]), 0.05, 0.01, false});
  PoseGraphSummary summary;
  const std::vector<Pose2> out = OptimizePoseGraph(initial, cs, {}, &summary);
  EXPECT_TRUE(summary.usable);
  EXPECT_LT(summary.final_cost, summary.initial_cost);
  EXPECT_THAT(out.front(), PoseNear(truth.front(), 1e-12, 1e-12));  // the map frame stays
  EXPECT_THAT(out.back(), PoseNear(truth.back(), 0.05, 0.01));
  EXPECT_LT(WorstError(out, truth), 0.3);
}

TEST(OptimizePoseGraph, AWrongRobustClosurePullsLittle) {
  const std::vector<Pose2> truth = Square();
  std::vector<PoseConstraint> cs = DriftingSteps(truth, 0.01);
  for (int i : {10, 20, 30, 40})
    cs.push_back({0, i, Between(truth[0], truth[i]), 0.05, 0.01, true});
  const std::vector<Pose2> initial = Chain(cs);
  const std::vector<Pose2> right = OptimizePoseGraph(initial, cs, {});
  // A closure 2 m and 0.3 rad off (a look-alike corridor), as robust as the right ones.
  cs.push_back({5, 25, Between(truth[5], truth[25]) * Pose2{2.0, 0.0, 0.3}, 0.05, 0.01, true});
  const std::vector<Pose2> with_wrong = OptimizePoseGraph(initial, cs, {});
  EXPECT_LT(WorstError(with_wrong, right), 0.1);
  // The same closure without the robust loss drags the square.
  cs.back().robust = false;
  EXPECT_GT(WorstError(OptimizePoseGraph(initial, cs, {}), right), 0.3);
}

TEST(OptimizePoseGraph, RefusesConstraintsOutsideThePosesOrWithoutSigma) {
  const std::vector<Pose2> poses(3);
  EXPECT_THAT(
      [&] {
        OptimizePoseGraph(poses, {{0, 3, {}, 0.05, 0.01, false}}, {});
      },
      ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("0 -> 3")));
  EXPECT_THROW(OptimizePoseGraph(poses, {{1, 1, {}, 0.05, 0.01, false}}, {}),
               std::invalid_argument);
  EXPECT_THAT(
      [&] {
        OptimizePoseGraph(poses, {{0, 1, {}, 0.0, 0.01, false}}, {});
      },
      ::testing::ThrowsMessage<std::invalid_argument>(::testing::HasSubstr("sigmas")));
}

TEST(OptimizePoseGraph, RepeatsExactly) {
  const std::vector<Pose2> truth = Square();
  std::vector<PoseConstraint> cs = DriftingSteps(truth, 0.02);
  cs.push_back({0, 40, Between(truth[0], truth[40]), 0.05, 0.01, true});
  const std::vector<Pose2> initial = Chain(cs);
  const std::vector<Pose2> a = OptimizePoseGraph(initial, cs, {});
  const std::vector<Pose2> b = OptimizePoseGraph(initial, cs, {});
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x, b[i].x);
    EXPECT_EQ(a[i].y, b[i].y);
    EXPECT_EQ(a[i].theta, b[i].theta);
  }
}

}  // namespace
}  // namespace dsloc
