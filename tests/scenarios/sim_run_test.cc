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
// say why in the commit. (Changed when Jinny's laser moved to the LMS200's 8 m mode.)
TEST(SimRun, GoldenTraceHash) {
  const SimRunSummary r = RunSim(HallWalk(10.0));
  EXPECT_EQ(HexDigest(r.trace_hash), "efce25f9b89d847d")
      << "trace hash is " << HexDigest(r.trace_hash);
}

TEST(SimRun, PeopleAreSeenAndOdometryDrifts) {
  const SimRunSummary r = RunSim(HallWalk(60.0));
  EXPECT_GT(r.pedestrian_hits, 100);
  EXPECT_GT(r.max_pedestrians, 6);
  EXPECT_GT(r.odometry_error, 0.05);  // drifting odometry, never white noise on the true pose
}

}  // namespace
}  // namespace dsloc
