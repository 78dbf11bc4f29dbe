// Tests of the loop closure search: in a ring corridor driven twice with a drifting front end,
// the second lap's key scans close on the first lap's submaps at their true relative poses.
// Source: core/mapping/loop_closure.h; the world and its scans built inline.
#include "core/mapping/loop_closure.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "core/raycast/ray_caster.h"
#include "tests/support/pose_matchers.h"

namespace dsloc {
namespace {

// A 12 m square with a 6 m block in its middle: a 3 m wide ring corridor, with two pillars
// so that its straight parts are not featureless.
OccupancyGrid Ring() {
  OccupancyGrid g(240, 240, 0.05, {}, Cell::kFree);
  for (int x = 0; x < 240; ++x) {
    for (int y = 0; y < 240; ++y) {
      const bool outer = x < 2 || y < 2 || x >= 238 || y >= 238;
      const bool block = x >= 60 && x < 180 && y >= 60 && y < 180;
      const bool pillar = (x >= 100 && x < 106 && y >= 10 && y < 16) ||
                          (x >= 224 && x < 230 && y >= 130 && y < 136);
      if (outer || block || pillar) g.Set({x, y}, Cell::kOccupied);
    }
  }
  return g;
}

// Two laps of the square path 1.5 m inside the outer wall, 0.3 m steps, turning on the spot in
// two 45 degree steps at each corner.
std::vector<Pose2> TwoLaps() {
  std::vector<Pose2> out{{1.5, 1.5, 0.0}};
  for (int lap = 0; lap < 2; ++lap) {
    for (int side = 0; side < 4; ++side) {
      for (int i = 0; i < 30; ++i) out.push_back(out.back() * Pose2{0.3, 0.0, 0.0});
      for (int i = 0; i < 2; ++i) out.push_back(out.back() * Pose2{0.0, 0.0, M_PI / 4});
    }
  }
  return out;
}

// A 181-beam half-circle scan (20 m) from each pose, by exact ray casting.
std::vector<LaserScan> ScansAt(const OccupancyGrid& world, const std::vector<Pose2>& poses) {
  const auto caster = MakeRayCaster("exact", world);
  const BeamFan fan{-M_PI / 2, M_PI / 180, 181, 20.0};
  std::vector<LaserScan> out;
  for (const Pose2& pose : poses) {
    out.push_back(
        {fan.angle_min, fan.angle_increment, 0.1, fan.max_range, caster->Scan(pose, fan)});
  }
  return out;
}

TEST(FindLoopClosures, SecondLapClosesAtTheTrueRelativePose) {
  const OccupancyGrid world = Ring();
  const std::vector<Pose2> truth = TwoLaps();
  const std::vector<LaserScan> scans = ScansAt(world, truth);
  // The front end drifts by 0.0003 rad per step: 0.04 rad and up to 0.35 m after one lap.
  std::vector<Pose2> front{truth.front()};
  for (std::size_t i = 1; i < truth.size(); ++i) {
    Pose2 step = Between(truth[i - 1], truth[i]);
    step.theta = NormalizeAngle(step.theta + 0.0003);
    front.push_back(front.back() * step);
  }
  ASSERT_GT(Distance(front[136], truth[136]), 0.15);  // the second lap's start is off
  std::vector<int> keys;
  for (int i = 0; i < static_cast<int>(truth.size()); ++i) keys.push_back(i);
  const std::vector<LoopClosure> loops = FindLoopClosures(scans, front, keys, {}, {});
  ASSERT_GE(loops.size(), 10u);
  int close = 0;
  for (const LoopClosure& l : loops) {
    EXPECT_GE(l.node - l.anchor, 30 + 9);  // min_key_gap after the submap's last key scan
    EXPECT_GE(l.inlier_fraction, 0.6);
    const Pose2 want =
        Between(truth[static_cast<std::size_t>(l.anchor)], truth[static_cast<std::size_t>(l.node)]);
    // None beyond the search window's reach: a few slide along the corridor (core/MAPPING.md,
    // "Accuracy of a closure"), which is what the pose graph's robust loss is for ...
    EXPECT_THAT(l.relative, PoseNear(want, 0.6, 0.025)) << l.anchor << " -> " << l.node;
    // ... and most as good as the lattice (the exact caster ends rays on cell faces).
    close +=
        Distance(l.relative, want) < 0.06 && AngleDistance(l.relative.theta, want.theta) < 0.01;
  }
  EXPECT_GE(close, static_cast<int>(0.8 * static_cast<double>(loops.size())));
  std::cerr << loops.size() << " closures, " << close << " within 0.06 m / 0.01 rad\n";
}

TEST(FindLoopClosures, NothingWhenDisabledOrNoPlaceIsRevisited) {
  const OccupancyGrid world = Ring();
  std::vector<Pose2> poses = TwoLaps();
  poses.resize(100);  // most of one lap: no place seen twice 30 key scans apart
  const std::vector<LaserScan> scans = ScansAt(world, poses);
  std::vector<int> keys;
  for (int i = 0; i < static_cast<int>(poses.size()); ++i) keys.push_back(i);
  LoopClosureParams p;
  p.search_radius = 1.0;
  EXPECT_TRUE(FindLoopClosures(scans, poses, keys, {}, p).empty());
  p.enabled = false;
  EXPECT_TRUE(FindLoopClosures(scans, poses, keys, {}, p).empty());
}

}  // namespace
}  // namespace dsloc
