// Headless sim runs: the trace hash repeats per seed, matches a golden value, covers all state.
// Source: scenarios/sim_run.h.
#include "scenarios/sim_run.h"

#include <gtest/gtest.h>

#include "sim/trace.h"

namespace dsloc {
namespace {

SimScenario HallWalk(double duration) {
  SimScenario s = LoadSimScenario(DSLOC_SOURCE_DIR "/scenarios/examples/hall_walk.yaml");
  s.duration = duration;
  return s;
}

TEST(SimRun, SameScenarioAndSeedGiveTheSameTraceHash) {
  const SimScenario s = HallWalk(8.0);
  std::vector<std::string> first, second;
  const SimRunSummary a = RunSim(s, [&](const std::string& l) { first.push_back(l); });
  const SimRunSummary b = RunSim(s, [&](const std::string& l) { second.push_back(l); });
  EXPECT_EQ(a.trace_hash, b.trace_hash);
  EXPECT_EQ(first, second);
  EXPECT_EQ(a.scans, 80);
  EXPECT_EQ(first.size(), 80u);
}

TEST(SimRun, DifferentSeedsDiffer) {
  SimScenario s = HallWalk(5.0);
  const auto a = RunSim(s).trace_hash;
  s.config.seed += 1;
  EXPECT_NE(a, RunSim(s).trace_hash);
}

// The golden hash pins the whole pipeline (Box2D stepping, social forces, odometry, LRF noise).
// A change that alters it changes every user's recorded traces: update it only on purpose, and
// say why in the commit. (Changed when Jinny's laser moved to the LMS200's 8 m mode, and when the
// hash came to cover every tick's state.)
TEST(SimRun, GoldenTraceHash) {
  const SimRunSummary r = RunSim(HallWalk(10.0));
  EXPECT_EQ(HexDigest(r.trace_hash), "deaa4e4558923e42")
      << "trace hash is " << HexDigest(r.trace_hash);
}

// Without lasers there are no scans; the hash still covers the seed, the length and every
// tick's robot and walker state.
TEST(SimRun, WithoutLasersTheHashStillCoversSeedDurationAndState) {
  SimScenario s = HallWalk(5.0);
  s.config.robot.lasers.clear();
  const SimRunSummary base = RunSim(s);
  EXPECT_EQ(base.scans, 0);
  EXPECT_EQ(RunSim(s).trace_hash, base.trace_hash);
  SimScenario other_seed = s;
  other_seed.config.seed += 1;
  EXPECT_NE(RunSim(other_seed).trace_hash, base.trace_hash);
  SimScenario longer = s;
  longer.duration = 5.01;
  EXPECT_NE(RunSim(longer).trace_hash, base.trace_hash);
  SimScenario moved = s;
  moved.config.start.x += 0.01;
  EXPECT_NE(RunSim(moved).trace_hash, base.trace_hash);
  SimScenario faster = s;
  faster.config.physics_hz = 200;
  EXPECT_NE(RunSim(faster).trace_hash, base.trace_hash);
}

// A walker's state is covered even when no laser sees it: one walker slower by 1 mm/s.
TEST(SimRun, TheHashCoversWalkersNoLaserSees) {
  SimScenario s = HallWalk(5.0);
  s.config.robot.lasers.clear();
  ASSERT_FALSE(s.config.crowd.walkers.empty());
  const auto base = RunSim(s).trace_hash;
  s.config.crowd.walkers.front().speed =
      s.config.crowd.walkers.front().speed.value_or(1.34) - 0.001;
  EXPECT_NE(RunSim(s).trace_hash, base);
}

TEST(SimRun, PeopleAreSeenAndOdometryDrifts) {
  const SimRunSummary r = RunSim(HallWalk(60.0));
  EXPECT_GT(r.pedestrian_hits, 100);
  EXPECT_GT(r.max_pedestrians, 6);
  EXPECT_GT(r.odometry_error, 0.05);  // drifting odometry, never white noise on the true pose
}

}  // namespace
}  // namespace dsloc
