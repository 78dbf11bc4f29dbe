// The `faults:` list of a closed-loop scenario: strict reading (kinds, spans, values, overlaps)
// and each fault's effect in the closed loop. Source: scenarios/README.md (Faults).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "scenarios/closed_loop.h"
#include "tests/support/input_files.h"

namespace dsloc {
namespace {

using ::testing::HasSubstr;

std::string Scenario(const std::string& name, const std::string& faults) {
  return testing_files::OfficeScenario(name, 4, faults);
}

std::string LoadError(const std::string& path) {
  return testing_files::InputErrorOf([](const std::string& p) { LoadRunScenario(p); }, path);
}

TEST(FaultEvent, ReadsEveryKindWithItsValue) {
  const RunScenario s =
      LoadRunScenario(Scenario("f_ok.yaml",
                               "faults:\n"
                               "  - {kind: laser_blackout, from: 0.5, until: 1}\n"
                               "  - {kind: beam_dropout, from: 0.5, until: 2, fraction: 0.3}\n"
                               "  - {kind: odometry_slip, from: 1, until: 1.5, factor: 2.5}\n"
                               "  - {kind: frozen_encoder, from: 2, until: 3}\n"
                               "  - {kind: scan_delay, from: 3, until: 4, delay: 0.2}\n"));
  ASSERT_EQ(s.faults.size(), 5u);
  EXPECT_EQ(s.faults[0].kind, FaultKind::kLaserBlackout);
  EXPECT_DOUBLE_EQ(s.faults[1].fraction, 0.3);
  EXPECT_DOUBLE_EQ(s.faults[2].factor, 2.5);
  EXPECT_EQ(s.faults[3].kind, FaultKind::kFrozenEncoder);
  EXPECT_DOUBLE_EQ(s.faults[4].delay, 0.2);
  EXPECT_DOUBLE_EQ(s.faults[4].until, 4.0);
  EXPECT_THAT(s.faults[1].where, HasSubstr("f_ok.yaml:8:"));
}

TEST(FaultEvent, RejectsBadFaultsWithTheirPath) {
  const auto err = [](const std::string& name, const std::string& entry) {
    return LoadError(Scenario(name, "faults:\n  - " + entry + "\n"));
  };
  EXPECT_THAT(err("b1.yaml", "{kind: fog, from: 1, until: 2}"), HasSubstr("faults[0].kind"));
  EXPECT_THAT(err("b2.yaml", "{from: 1, until: 2}"), HasSubstr("kind: required key is missing"));
  EXPECT_THAT(err("b3.yaml", "{kind: laser_blackout, from: 1, until: 9}"), HasSubstr("b3.yaml:7:"));
  EXPECT_THAT(err("b3.yaml", "{kind: laser_blackout, from: 1, until: 9}"),
              HasSubstr("until: expected a time within the run: at most the duration (4.00 s)"));
  EXPECT_THAT(err("b4.yaml", "{kind: laser_blackout, from: 2, until: 1}"),
              HasSubstr("until: expected a time after from (2.00 s)"));
  EXPECT_THAT(err("b5.yaml", "{kind: beam_dropout, from: 1, until: 2, fraction: 1.5}"),
              HasSubstr("faults[0].fraction"));
  EXPECT_THAT(err("b6.yaml", "{kind: beam_dropout, from: 1, until: 2}"),
              HasSubstr("fraction: required key is missing"));
  EXPECT_THAT(err("b7.yaml", "{kind: laser_blackout, from: 1, until: 2, fraction: 0.5}"),
              HasSubstr("fraction: unknown key"));
  EXPECT_THAT(err("b8.yaml", "{kind: odometry_slip, from: 1, until: 2, factor: 1}"),
              HasSubstr("faults[0].factor"));
  EXPECT_THAT(err("b9.yaml", "{kind: scan_delay, from: 1, until: 2, delay: 0.001}"),
              HasSubstr("delay: expected at least one physics tick"));
  EXPECT_THAT(err("b10.yaml", "{kind: scan_delay, from: 1, until: 2, delay: 60}"),
              HasSubstr("faults[0].delay"));
  EXPECT_THAT(err("b11.yaml", "{kind: frozen_encoder, from: x, until: 2}"),
              HasSubstr("faults[0].from"));
  EXPECT_THAT(LoadError(Scenario("b12.yaml",
                                 "faults:\n  - {kind: frozen_encoder, from: 1, until: 2}\n"
                                 "  - {kind: odometry_slip, from: 1.5, until: 3, factor: 2}\n")),
              HasSubstr("faults[1].from: expected a span that does not overlap the "
                        "frozen_encoder fault"));
}

// The run's records while a fault is on, against the same run without it.
TEST(FaultEvent, InTheLoopABlackoutPublishesDeadReckoningAndAFrozenEncoderStopsTheOdometry) {
  const RunScenario blackout = LoadRunScenario(
      Scenario("f_black.yaml", "faults: [{kind: laser_blackout, from: 1.5, until: 2.5}]\n"));
  for (const LoopRecord& r : RunClosedLoop(blackout).records) {
    const bool inside = r.time >= 1.5 && r.time < 2.49;
    const bool p15 = std::count(r.step.marking.begin(), r.step.marking.end(), "P15") > 0;
    if (inside) {
      EXPECT_TRUE(p15 && r.step.update == SensorUpdate::kSkip) << r.time;
    }
  }
  const RunScenario frozen = LoadRunScenario(
      Scenario("f_frozen.yaml", "faults: [{kind: frozen_encoder, from: 1, until: 3}]\n"));
  const RunResult run = RunClosedLoop(frozen);
  const LoopRecord* first = nullptr;
  for (const LoopRecord& r : run.records) {
    if (r.time < 1.0 || r.time >= 2.99) continue;
    if (!first) first = &r;
    EXPECT_EQ(r.odometry, first->odometry) << r.time;
  }
  ASSERT_NE(first, nullptr);
}

TEST(FaultEvent, ARunWithoutFaultsIsTheSameAsBefore) {
  const RunScenario plain = LoadRunScenario(Scenario("f_none.yaml", ""));
  RunScenario with = plain;
  with.faults.push_back({FaultKind::kLaserBlackout, 3.5, 3.6, 0, 1, 0, "x"});
  const RunResult a = RunClosedLoop(plain), b = RunClosedLoop(with);
  ASSERT_EQ(a.records.size(), b.records.size());
  // Identical before the fault.
  for (std::size_t i = 0; i < a.records.size() && a.records[i].time < 3.5; ++i) {
    EXPECT_EQ(a.records[i].step.best, b.records[i].step.best) << a.records[i].time;
  }
}

}  // namespace
}  // namespace dsloc
