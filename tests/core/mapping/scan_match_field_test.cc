// Tests of the distance-field scan matcher: it recovers an offset pose in a room, keeps the
// odometry along a corridor's open direction, and its Gauss-Newton step stays in its basin.
// Source: core/mapping/scan_match_field.h; rooms and scans built inline.
#include "core/mapping/scan_match_field.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/raycast/ray_caster.h"
#include "tests/support/pose_matchers.h"

namespace dsloc {
namespace {

OccupancyGrid Box(int w, int h, bool with_pillar) {
  OccupancyGrid g(w, h, 0.05, {}, Cell::kFree);
  for (int x = 0; x < w; ++x) {
    for (int y = 0; y < h; ++y) {
      // One cell thick, like a reference built from end points (a thicker wall would give the
      // distance field a flat bottom as wide as the wall).
      const bool wall = x < 1 || y < 1 || x >= w - 1 || y >= h - 1;
      const bool pillar = with_pillar && x >= 50 && x < 56 && y >= 30 && y < 36;
      if (wall || pillar) g.Set({x, y}, Cell::kOccupied);
    }
  }
  return g;
}

std::vector<Vec2> EndPoints(const OccupancyGrid& world, const Pose2& sensor) {
  const BeamFan fan{-M_PI / 2, M_PI / 180, 181, 20.0};
  const std::vector<double> r = MakeRayCaster("exact", world)->Scan(sensor, fan);
  std::vector<Vec2> out;
  for (int i = 0; i < fan.count; ++i) {
    if (!std::isfinite(r[i])) continue;
    const double a = fan.angle_min + i * fan.angle_increment;
    out.push_back({r[i] * std::cos(a), r[i] * std::sin(a)});
  }
  return out;
}

TEST(MatchOnField, RecoversAnOffsetPoseInARoom) {
  const OccupancyGrid room = Box(120, 80, true);  // 6 m x 4 m with a pillar
  const ReferenceField field(room, 0.5);
  const Pose2 truth{2.0, 2.0, 0.3};
  const Pose2 predicted{2.17, 1.88, 0.38};
  const FieldMatch m = MatchOnField(field, EndPoints(room, truth), predicted, {});
  // The exact caster ends rays on the face of a wall cell, half a cell before its centre.
  EXPECT_THAT(m.pose, PoseNear(truth, 0.035, 0.005));
  EXPECT_GT(m.coarse_score, 0.5);
}

TEST(MatchOnField, KeepsThePredictionAlongACorridor) {
  const OccupancyGrid corridor = Box(1200, 40, false);  // 60 m x 2 m, ends out of range
  const ReferenceField field(corridor, 0.5);
  const Pose2 truth{30.0, 1.0, 0.0};
  const Pose2 predicted{30.2, 1.06, 0.02};  // 0.2 m ahead along the corridor
  const FieldMatch m = MatchOnField(field, EndPoints(corridor, truth), predicted, {});
  EXPECT_NEAR(m.pose.y, truth.y, 0.02);      // across: corrected
  EXPECT_NEAR(m.pose.theta, 0.0, 0.005);     // heading: corrected
  EXPECT_NEAR(m.pose.x, predicted.x, 0.05);  // along: nothing to see, the odometry stands
}

TEST(MatchOnField, GaussNewtonDoesNotLeaveTheCorrelativeBasin) {
  const OccupancyGrid room = Box(120, 80, true);
  const ReferenceField field(room, 0.5);
  // A ring of 0.4 m readings (a person hugging the laser) 0.85 m from the pillar's face: at the
  // edge of the correlative window the ring comes within Gauss-Newton's reach of the pillar,
  // which would pull it on (0.47 m in the map builder case this guards); the result stays within
  // the window plus one cell.
  std::vector<Vec2> ring;
  for (int i = 0; i < 90; ++i) ring.push_back({0.4 * std::cos(i * 0.07), 0.4 * std::sin(i * 0.07)});
  FieldMatchParams p;
  const Pose2 predicted{1.65, 1.65, 0.0};  // the pillar face 0.85 m away
  const FieldMatch m = MatchOnField(field, ring, predicted, p);
  const Pose2 moved = Between(predicted, m.pose);
  EXPECT_LE(std::abs(moved.x), p.search_xy + 0.05 + 1e-9);
  EXPECT_LE(std::abs(moved.y), p.search_xy + 0.05 + 1e-9);
}

TEST(MatchOnField, BranchAndBoundFindsTheExhaustiveSearchsWinner) {
  // Without a pyramid every pose of the window is scored; with one, blocks are cut by their
  // bounds. The winner (and so the refined pose) must be the same, ties included: a symmetric room
  // and a ring of readings seen from its centre give equal scores.
  const OccupancyGrid room = Box(120, 80, true);
  const ReferenceField exhaustive(room, 0.5, 0);
  const FieldMatchParams p;
  const ReferenceField bounded(room, 0.5, PyramidLevelsFor(p, 0.05));
  ASSERT_EQ(bounded.pyramid_levels(), 4);  // 13 x 13 translations in one 16 x 16 block
  std::vector<Vec2> ring;
  for (int i = 0; i < 90; ++i) ring.push_back({0.4 * std::cos(i * 0.07), 0.4 * std::sin(i * 0.07)});
  const std::vector<std::pair<Pose2, std::vector<Vec2>>> cases = {
      {{2.17, 1.88, 0.38}, EndPoints(room, {2.0, 2.0, 0.3})},
      {{4.6, 3.1, -2.0}, EndPoints(room, {4.5, 3.3, -1.9})},
      {{1.65, 1.65, 0.0}, ring},
      {{3.0, 2.0, 0.0}, EndPoints(Box(120, 80, false), {3.0, 2.0, 0.0})}};
  for (const auto& [predicted, points] : cases) {
    const FieldMatch a = MatchOnField(exhaustive, points, predicted, p);
    const FieldMatch b = MatchOnField(bounded, points, predicted, p);
    EXPECT_EQ(a.coarse_score, b.coarse_score);
    EXPECT_EQ(a.pose.x, b.pose.x);
    EXPECT_EQ(a.pose.y, b.pose.y);
    EXPECT_EQ(a.pose.theta, b.pose.theta);
    EXPECT_LT(b.candidates, a.candidates);  // the point of the bounds
  }
}

}  // namespace
}  // namespace dsloc
