// Timed kidnap ("carry") events of closed-loop scenarios: strict reading and the teleport in the
// closed loop (the truth jumps, the odometry does not). Source: scenarios/README.md (events).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "scenarios/closed_loop.h"
#include "tests/support/input_files.h"

namespace dsloc {
namespace {

using ::testing::HasSubstr;

// PSR2 in the office, known start, 3 s; `events` is appended as given.
std::string Scenario(const std::string& name, const std::string& events) {
  return testing_files::WriteTemp(name, std::string("world: ") + DSLOC_SOURCE_DIR +
                                            "/sim/worlds/office.yaml\nrobot: " + DSLOC_SOURCE_DIR +
                                            "/robots/psr2.yaml\nstart: [3.0, 2.5, 0]\nduration: 3\n"
                                            "localization: {initial_pose: known}\n" +
                                            events);
}

std::string LoadError(const std::string& path) {
  return testing_files::InputErrorOf([](const std::string& p) { LoadRunScenario(p); }, path);
}

TEST(KidnapEvent, ReadsTimesAndPosesInOrder) {
  const RunScenario s = LoadRunScenario(Scenario("k_ok.yaml",
                                                 "events:\n  - {at: 0.5, kidnap: [10.0, 2.5, 90]}\n"
                                                 "  - {at: 2, kidnap: [3.0, 2.5, -180]}\n"));
  ASSERT_EQ(s.kidnaps.size(), 2u);
  EXPECT_DOUBLE_EQ(s.kidnaps[0].at, 0.5);
  EXPECT_DOUBLE_EQ(s.kidnaps[0].to.x, 10.0);
  EXPECT_DOUBLE_EQ(s.kidnaps[0].to.y, 2.5);
  EXPECT_NEAR(s.kidnaps[0].to.theta, std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(std::abs(s.kidnaps[1].to.theta), std::numbers::pi, 1e-12);
  EXPECT_THAT(s.kidnaps[1].where, HasSubstr("k_ok.yaml:8:"));
}

TEST(KidnapEvent, RejectsBadEventsWithTheirPath) {
  const std::string late =
      LoadError(Scenario("k1.yaml", "events:\n  - {at: 3, kidnap: [10, 2.5, 0]}\n"));
  EXPECT_THAT(late, HasSubstr("k1.yaml:7:"));
  EXPECT_THAT(late, HasSubstr("a time before the end of the run (duration 3"));
  EXPECT_THAT(LoadError(Scenario("k2.yaml",
                                 "events:\n  - {at: 2, kidnap: [10, 2.5, 0]}\n"
                                 "  - {at: 1, kidnap: [3, 2.5, 0]}\n")),
              HasSubstr("a time after the previous event's (2"));
  EXPECT_THAT(LoadError(Scenario("k3.yaml", "events:\n  - {at: 1, kidnap: [10, 2.5]}\n")),
              HasSubstr("kidnap"));
  EXPECT_THAT(LoadError(Scenario("k4.yaml", "events:\n  - {at: 1, carry: [10, 2.5, 0]}\n")),
              HasSubstr("kidnap: required key is missing"));
  EXPECT_THAT(LoadError(Scenario("k5.yaml", "events:\n  - {at: -1, kidnap: [10, 2.5, 0]}\n")),
              HasSubstr("at"));
  EXPECT_THAT(
      LoadError(Scenario("k6.yaml", "events:\n  - {at: 1, kidnap: [10, 2.5, 0], why: x}\n")),
      HasSubstr("why: unknown key"));
}

TEST(KidnapEvent, TargetInAWallIsAnInputErrorOfTheRun) {
  const RunScenario s =
      LoadRunScenario(Scenario("k_wall.yaml", "events:\n  - {at: 1, kidnap: [12.0, 2.5, 0]}\n"));
  const std::string err =
      testing_files::InputErrorOf([&](const std::string&) { RunClosedLoop(s); }, std::string());
  EXPECT_THAT(err, HasSubstr("k_wall.yaml:7:"));
  EXPECT_THAT(err, HasSubstr("kidnap: (12.00, 2.50) is outside the map, inside an obstacle"));
}

TEST(KidnapEvent, TheTruthJumpsAndTheOdometryDoesNot) {
  const RunScenario s =
      LoadRunScenario(Scenario("k_run.yaml", "events:\n  - {at: 1.5, kidnap: [10.0, 2.5, 90]}\n"));
  const RunResult r = RunClosedLoop(s);
  ASSERT_GT(r.records.size(), 20u);
  const LoopRecord* before = nullptr;
  const LoopRecord* after = nullptr;
  for (const LoopRecord& rec : r.records) {
    // The carry happens at 1.5 s, after the scan of that instant.
    if (rec.time <= 1.5) before = &rec;
    if (rec.time > 1.5 && !after) after = &rec;
  }
  ASSERT_NE(before, nullptr);
  ASSERT_NE(after, nullptr);
  // Before the event the robot is near its start; one scan after it, near the target.
  EXPECT_LT(Distance(before->truth, Pose2{3.0, 2.5, 0.0}), 1.0);
  EXPECT_LT(Distance(after->truth, Pose2{10.0, 2.5, 0.0}), 0.2);
  EXPECT_LT(AngleDistance(after->truth.theta, std::numbers::pi / 2), 0.2);
  // The odometry moves only by what the wheels did in one scan period.
  EXPECT_LT(Distance(before->odometry, after->odometry), 0.2);
  EXPECT_GT(Distance(before->truth, after->truth), 5.0);
}

}  // namespace
}  // namespace dsloc
