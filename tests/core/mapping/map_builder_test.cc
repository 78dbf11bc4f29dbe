// Tests of map building: registration against all previous scans corrects drifting odometry.
// Source: Lee & Chung (2006) Sec. II-C; scans synthesised by ray casting a known room.
#include "core/mapping/map_builder.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/common/random.h"
#include "core/raycast/ray_caster.h"

namespace dsloc {
namespace {

// A 12 m x 8 m room with an inner block and a pillar, 0.05 m cells.
OccupancyGrid Room() {
  OccupancyGrid g(240, 160, 0.05, {}, Cell::kFree);
  for (int x = 0; x < 240; ++x) {
    for (int y = 0; y < 160; ++y) {
      const bool wall = x < 2 || y < 2 || x >= 238 || y >= 158;
      const bool block = x >= 100 && x < 140 && y >= 60 && y < 80;
      const bool pillar = x >= 40 && x < 46 && y >= 110 && y < 116;
      if (wall || block || pillar) g.Set({x, y}, Cell::kOccupied);
    }
  }
  return g;
}

struct SimRun {
  std::vector<MapInput> inputs;
  std::vector<Pose2> truth;
};

// A loop around the block; odometry drifts by a heading bias and scale error.
SimRun Simulate(const OccupancyGrid& room) {
  const auto caster = MakeRayCaster("exact", room);
  Rng rng = Rng::Stream(7, "map_builder_test");
  SimRun run;
  Pose2 odo{};
  const int n = 160;
  for (int i = 0; i < n; ++i) {
    const double u = 2.0 * M_PI * i / n;
    const Pose2 truth{6.0 + 4.0 * std::cos(u), 4.0 + 2.6 * std::sin(u),
                      NormalizeAngle(u + M_PI / 2)};
    if (i > 0) {
      Pose2 d = Between(run.truth.back(), truth);
      d = {d.x * 1.03, d.y, d.theta + 0.004};  // drift
      odo = odo * d;
    }
    LaserScan s;
    s.angle_min = -M_PI / 2;
    s.angle_increment = M_PI / 180;
    s.range_min = 0.01;
    s.range_max = 20.0;
    s.ranges.assign(181, kNoReturn);
    s.ranges = caster->Scan(truth, FanOf(s));
    for (double& r : s.ranges) {
      if (std::isfinite(r)) r += rng.Normal(0.0, 0.01);
    }
    run.truth.push_back(truth);
    run.inputs.push_back({odo, s});
  }
  return run;
}

double MeanError(const std::vector<Pose2>& a, const std::vector<Pose2>& b) {
  double s = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) s += Distance(a[i], b[i]);
  return s / static_cast<double>(a.size());
}

TEST(MapBuilder, RegistrationCorrectsDriftingOdometry) {
  const OccupancyGrid room = Room();
  const SimRun run = Simulate(room);
  MapBuilderParams p;
  p.initial_pose = run.truth.front();
  const std::vector<Pose2> odo = OdometryPoses(run.inputs, p.initial_pose);
  const MapBuildResult r = BuildMap(run.inputs, p);
  ASSERT_EQ(r.poses.size(), run.inputs.size());
  const double e_odo = MeanError(odo, run.truth), e_reg = MeanError(r.poses, run.truth);
  std::cerr << "mean error odometry " << e_odo << " m, registered " << e_reg << " m, registered "
            << r.registered << "/" << run.inputs.size() << "\n";
  EXPECT_GT(e_odo, 0.5);
  EXPECT_LT(e_reg, 0.1);  // measured 0.051 m (odometry 1.05 m)
  EXPECT_GE(r.registered, 150);
  EXPECT_GT(r.grid.CountOf(Cell::kOccupied), 500u);
  EXPECT_FALSE(r.features.lines.empty());
}

TEST(MapBuilder, NoRegistrationFollowsOdometryAndIsDeterministic) {
  const SimRun run = Simulate(Room());
  MapBuilderParams p;
  p.registration = false;
  const MapBuildResult a = BuildMap(run.inputs, p);
  EXPECT_EQ(a.registered, 0);
  const std::vector<Pose2> odo = OdometryPoses(run.inputs, {});
  for (std::size_t i = 0; i < odo.size(); ++i) EXPECT_EQ(a.poses[i], odo[i]);
  MapBuilderParams q;
  const MapBuildResult b1 = BuildMap(run.inputs, q), b2 = BuildMap(run.inputs, q);
  EXPECT_EQ(b1.poses, b2.poses);
  EXPECT_EQ(b1.grid, b2.grid);
}

TEST(MapBuilder, OneCorruptedScanDoesNotDerailTheRest) {
  const OccupancyGrid room = Room();
  const SimRun clean = Simulate(room);
  SimRun run = clean;
  for (double& r : run.inputs[60].scan.ranges) r = 0.4;  // a person in front of the laser
  MapBuilderParams p;
  p.initial_pose = run.truth.front();
  const MapBuildResult r = BuildMap(run.inputs, p);
  const MapBuildResult c = BuildMap(clean.inputs, p);
  EXPECT_GE(r.rejected, 1);
  double late = 0.0, late_clean = 0.0;
  for (std::size_t i = 100; i < r.poses.size(); ++i) {
    late = std::max(late, Distance(r.poses[i], run.truth[i]));
    late_clean = std::max(late_clean, Distance(c.poses[i], run.truth[i]));
  }
  std::cerr << "max error after scan 100: " << late << " m (clean run " << late_clean << " m)\n";
  EXPECT_LT(late, late_clean + 0.05);
}

}  // namespace
}  // namespace dsloc
