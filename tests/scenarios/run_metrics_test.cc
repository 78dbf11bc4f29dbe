// The figures of a run: "no value" stays empty (never 0), the always-update comparison is one
// more check, and map sources state their robot's drive. Source: scenarios/run_metrics.h,
// scenarios/checked_run.h, scenarios/map_source.h.
#include "scenarios/run_metrics.h"

#include <gtest/gtest.h>

#include <limits>

#include "scenarios/checked_run.h"
#include "scenarios/map_source.h"
#include "tests/support/input_files.h"

namespace dsloc {
namespace {

LoopRecord Update(double t, double corruption, std::optional<double> error,
                  std::vector<std::string> marking) {
  LoopRecord r;
  r.time = t;
  r.update.time = t;
  r.update.corruption_percent = corruption;
  r.update.reliability_percent = 60.0;
  r.update.position_error = error;
  r.update.marking = std::move(marking);
  return r;
}

TEST(RunMetrics, NoValueIsEmptyNotZero) {
  RunResult r;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  r.records.push_back(Update(0.1, nan, std::nullopt, {"P17"}));
  const RunMetrics m = MeasureRun(r);
  EXPECT_FALSE(m.max_corruption_percent.has_value());
  EXPECT_FALSE(m.final_error_m.has_value());
  EXPECT_FALSE(m.first_p16_s.has_value());
  EXPECT_EQ(m.skipped_update_percent, 0.0);
  EXPECT_FALSE(MeasureRun(RunResult{}).skipped_update_percent.has_value());
}

TEST(RunMetrics, ExtremesOverTheFiniteMeasurements) {
  RunResult r;
  r.records.push_back(Update(0.1, 12.0, 0.5, {"P11"}));
  r.records.push_back(Update(0.2, std::numeric_limits<double>::quiet_NaN(), 0.3, {"P10"}));
  r.records.push_back(Update(0.3, 40.0, 0.2, {"P10"}));
  r.records.push_back(Update(0.4, 7.0, 0.1, {"P10"}));
  r.max_error = 0.5;
  const RunMetrics m = MeasureRun(r);
  EXPECT_EQ(m.max_corruption_percent, 40.0);
  EXPECT_EQ(m.min_reliability_percent, 60.0);
  EXPECT_EQ(m.final_error_m, 0.1);
  EXPECT_EQ(m.max_error_m, 0.5);
  EXPECT_EQ(m.skipped_update_percent, 25.0);
}

TEST(CheckedRun, AlwaysUpdateComparisonIsOneMoreCheck) {
  RunScenario s = LoadRunScenario(DSLOC_SOURCE_DIR "/scenarios/paper/psr2_delivery.yaml");
  s.sim.duration = 2.0;
  s.expect = Expectations{};
  const RunResult plain = RunAndCheck(s);
  EXPECT_TRUE(plain.checks.empty());
  s.expect.beats_always_update = true;
  RunOptions o;
  o.seed = 2;
  const RunResult compared = RunAndCheck(s, o);
  ASSERT_EQ(compared.checks.size(), 1u);
  EXPECT_EQ(compared.checks[0].name, "max error below the always-update run");
  EXPECT_NE(compared.checks[0].detail.find("m without (t in [0, 2] s)"), std::string::npos)
      << compared.checks[0].detail;
  EXPECT_EQ(AllPassed(compared.checks), compared.checks[0].pass);
  EXPECT_EQ(compared.trace_hash, RunClosedLoop(s, o).trace_hash);  // the comparison is a 2nd run
}

TEST(MapSource, TheDriveComesFromTheInput) {
  const std::string omni = testing_files::WriteTemp(
      "omni_walk.yaml", std::string("world: ") + DSLOC_SOURCE_DIR +
                            "/sim/worlds/office.yaml\nrobot: " + DSLOC_SOURCE_DIR +
                            "/robots/psr2.yaml\nstart: [3.0, 2.5, 0]\nduration: 1\n");
  EXPECT_EQ(MapSourceDrive(omni), DriveType::kOmni);
  EXPECT_EQ(MapSourceDrive(DSLOC_SOURCE_DIR "/scenarios/mapping/fig5_map_building.yaml"),
            DriveType::kDifferential);
  EXPECT_EQ(MapSourceDrive("/no/such/intel.log.gz"), kCarmenLogDrive);
}

}  // namespace
}  // namespace dsloc
