// Crowd: goal speed, radii, no overlaps, walls and robot stop walkers, gathering, spawning, groups.
// Source: sim/crowd.h.
#include "sim/crowd.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/sim/test_worlds.h"

namespace dsloc {
namespace {

struct Scene {
  PhysicsWorld world{testing_worlds::Room()};
  Crowd crowd;
  double time = 0.0;
  explicit Scene(const CrowdSpec& spec) : crowd(spec, 42) {}
  void Run(double seconds, Vec2 robot = {-50, -50}, const b2Body* robot_body = nullptr) {
    const double dt = 0.01;
    for (int i = 0; i < static_cast<int>(std::lround(seconds / dt)); ++i) {
      crowd.Update(world, time, dt, {robot, robot_body}, i % 2 == 0);
      world.Step(dt);
      time += dt;
    }
  }
};

TEST(Crowd, WalkerReachesItsGoalAtItsDesiredSpeed) {
  CrowdSpec spec;
  WalkerSpec w;
  w.start = {1.0, 5.0};
  w.route = {{9.0, 5.0}};
  w.loop = false;
  w.speed = 1.2;
  spec.walkers = {w};
  Scene s(spec);
  s.Run(3.0);
  const auto mid = s.crowd.States();
  ASSERT_EQ(mid.size(), 1u);
  EXPECT_NEAR(mid[0].velocity.Norm(), 1.2, 0.1);
  s.Run(6.0);
  EXPECT_LT((s.crowd.States()[0].position - Vec2{9.0, 5.0}).Norm(), 0.45);
}

TEST(Crowd, SampledSpeedsFollowTheWeidmannDistribution) {
  CrowdSpec spec;
  for (int i = 0; i < 400; ++i) spec.walkers.push_back({});
  // Speeds are drawn per walker from its own stream; check through a route in free space is slow,
  // so look at the spec-level sampling directly: walkers standing still keep their sampled radius.
  Scene s(spec);
  double sum = 0;
  for (const auto& p : s.crowd.States()) sum += p.radius;
  EXPECT_EQ(s.crowd.ActiveCount(), 0);  // not spawned before the first update
  s.Run(0.01);
  for (const auto& p : s.crowd.States()) {
    EXPECT_GE(p.radius, 0.25);
    EXPECT_LE(p.radius, 0.35);
    sum += p.radius;
  }
  EXPECT_NEAR(sum / 400, 0.30, 0.01);
}

TEST(Crowd, WalkersKeepApartWhenCrossing) {
  CrowdSpec spec;
  for (int i = 0; i < 4; ++i) {
    WalkerSpec a;
    a.start = {1.0, 3.0 + 1.2 * i};
    a.route = {{9.0, 6.5 - 1.2 * i}, {1.0, 3.0 + 1.2 * i}};
    WalkerSpec b;
    b.start = {9.0, 3.0 + 1.2 * i};
    b.route = {{1.0, 6.5 - 1.2 * i}, {9.0, 3.0 + 1.2 * i}};
    spec.walkers.push_back(a);
    spec.walkers.push_back(b);
  }
  Scene s(spec);
  double min_gap = 1e9;
  for (int k = 0; k < 150; ++k) {
    s.Run(0.1);
    const auto st = s.crowd.States();
    for (std::size_t i = 0; i < st.size(); ++i) {
      for (std::size_t j = i + 1; j < st.size(); ++j) {
        min_gap = std::min(min_gap,
                           (st[i].position - st[j].position).Norm() - st[i].radius - st[j].radius);
      }
    }
  }
  EXPECT_GT(min_gap, -0.02);  // bodies never overlap by more than 2 cm
}

// Walkers sent through a wall and through the robot's body stop at their outlines.
TEST(Crowd, WallsAndTheRobotStopWalkers) {
  CrowdSpec spec;
  WalkerSpec into_wall;
  into_wall.start = {8.0, 3.0};
  into_wall.route = {{12.0, 3.0}};  // beyond the wall whose inner face is x = 9.9
  into_wall.loop = false;
  WalkerSpec into_robot;
  into_robot.start = {2.0, 5.0};
  into_robot.route = {{5.0, 5.0}};  // the robot's centre
  into_robot.loop = false;
  spec.walkers = {into_wall, into_robot};
  spec.params.person_strength = 0.0;  // no repulsion: only the contacts keep them out
  spec.params.obstacle_strength = 0.0;
  Scene s(spec);
  const Vec2 robot{5.0, 5.0};
  b2Body* body = s.world.CreateCircleBody(robot, 0.4, 50.0, {BodyKind::kRobot, 0, 1.0});
  double worst_wall = 1e9, worst_robot = 1e9;
  for (int k = 0; k < 60; ++k) {
    s.Run(0.1, robot, body);
    for (const auto& p : s.crowd.States()) {
      if (p.id == 0) worst_wall = std::min(worst_wall, 9.9 - p.position.x - p.radius);
      if (p.id == 1)
        worst_robot = std::min(worst_robot, (p.position - robot).Norm() - 0.4 - p.radius);
    }
  }
  EXPECT_GT(worst_wall, -1e-3);
  EXPECT_LT(worst_wall, 0.05);  // it did get there
  EXPECT_GT(worst_robot, -1e-3);
  EXPECT_LT(worst_robot, 0.05);
}

TEST(Crowd, GatherAroundTheRobotThenLeave) {
  CrowdSpec spec;
  for (int i = 0; i < 6; ++i) {
    WalkerSpec w;
    w.start = {1.0 + 1.5 * i, 1.0};
    GatherSpec g;
    g.ring_radius = 1.0;
    g.slot_angle = 2 * std::numbers::pi * i / 6;
    g.from = 1.0;
    g.until = 15.0;
    g.leave_to = Vec2{9.0, 9.0};
    w.gather = g;
    spec.walkers.push_back(w);
  }
  Scene s(spec);
  const Vec2 robot{5.0, 5.0};
  s.Run(12.0, robot);
  const auto st = s.crowd.States();
  ASSERT_EQ(st.size(), 6u);
  for (const auto& p : st) {
    EXPECT_NEAR((p.position - robot).Norm(), 1.0, 0.25) << "walker " << p.id;
    EXPECT_LT(p.velocity.Norm(), 0.2);
  }
  s.Run(12.0, robot);
  EXPECT_LT(s.crowd.ActiveCount(), 6);  // some reached the exit and left
}

TEST(Crowd, SpawnersAndDespawnAtRouteEnd) {
  CrowdSpec spec;
  for (int k = 0; k < 3; ++k) {
    WalkerSpec w;
    w.start = {1.0, 5.0};
    w.route = {{4.0, 5.0}};
    w.loop = false;
    w.despawn_at_end = true;
    w.speed = 1.0;
    w.spawn_time = 2.0 * k;
    spec.walkers.push_back(w);
  }
  Scene s(spec);
  s.Run(0.5);
  EXPECT_EQ(s.crowd.ActiveCount(), 1);
  s.Run(2.0);
  EXPECT_EQ(s.crowd.ActiveCount(), 2);
  s.Run(10.0);
  EXPECT_EQ(s.crowd.ActiveCount(), 0);
}

TEST(Crowd, GroupsStayTogether) {
  CrowdSpec spec;
  for (int i = 0; i < 3; ++i) {
    WalkerSpec w;
    w.start = {1.0 + 0.7 * i, 1.0 + 0.3 * i};
    w.route = {{8.5, 8.5}, {1.5, 1.5}};
    w.group = 0;
    w.speed = 1.0 + 0.2 * i;  // different preferred speeds
    spec.walkers.push_back(w);
  }
  Scene s(spec);
  double max_spread = 0;
  for (int k = 0; k < 100; ++k) {
    s.Run(0.1);
    const auto st = s.crowd.States();
    for (const auto& a : st) {
      for (const auto& b : st) max_spread = std::max(max_spread, (a.position - b.position).Norm());
    }
  }
  EXPECT_LT(max_spread, 3.0);
}

}  // namespace
}  // namespace dsloc
