// The error of the published pose: which scans count (P16, outside the grace after a kidnap),
// what is wrong, "no value" as empty, the `published_error` key, and the check in a closed loop.
// Source: scenarios/published_error.h; scenarios/README.md (`published_error`).
#include "scenarios/published_error.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numbers>

#include "scenarios/closed_loop.h"
#include "tests/support/input_files.h"

namespace dsloc {
namespace {

using ::testing::HasSubstr;

constexpr double kDeg = std::numbers::pi / 180.0;

UpdateRecord Scan(double t, bool p16, std::optional<double> error, double angle_deg = 1.0) {
  UpdateRecord u;
  u.time = t;
  u.marking = {"P2", "P3", "P5", "P7", "P10", "P12", p16 ? "P16" : "P15"};
  u.position_error = error;
  if (error) u.position_angle_error = -angle_deg * kDeg;
  return u;
}

TEST(PublishedError, AWrongPublishedScanFailsTheCheck) {
  const std::vector<UpdateRecord> run = {Scan(0.1, true, 0.1), Scan(0.2, true, 0.8),
                                         Scan(0.3, false, 3.0), Scan(0.4, true, 0.2, 12.0),
                                         Scan(0.5, true, 0.05)};
  const PublishedErrorBounds bounds;
  const PublishedErrorFigures f = MeasurePublishedError(run, bounds);
  EXPECT_EQ(f.published_scans, 4);
  EXPECT_EQ(f.wrong_published_scans, 2);    // 0.8 m, and 12 deg (the heading's sign ignored)
  EXPECT_DOUBLE_EQ(*f.worst_error_m, 0.8);  // not the 3 m of the dead-reckoning scan
  EXPECT_DOUBLE_EQ(*f.worst_error_at_s, 0.2);
  EXPECT_NEAR(*f.worst_angle_deg, 12.0, 1e-9);
  EXPECT_DOUBLE_EQ(*f.first_correct_s, 0.1);
  EXPECT_EQ(f.p16_left_count, 1);
  const ExpectationResult r = CheckPublishedError(f, bounds);
  EXPECT_FALSE(r.pass);
  EXPECT_EQ(r.name, "published pose error < 0.50 m and < 10.0 deg");
  EXPECT_THAT(r.detail, HasSubstr("2 of 4 published scans wrong; worst 0.800 m (at 0.20 s)"));
  EXPECT_THAT(r.detail, HasSubstr("12.0 deg"));
  EXPECT_DOUBLE_EQ(*f.first_wrong_s, 0.2);  // the check failed with the first wrong scan
  EXPECT_EQ(r.failed_at_s, 0.2);
  // At the bound is not below it.
  EXPECT_EQ(MeasurePublishedError({Scan(0.1, true, 0.5)}, bounds).wrong_published_scans, 1);
  const std::vector<UpdateRecord> good = {Scan(0.1, true, 0.1), Scan(0.2, false, 2.0)};
  const PublishedErrorFigures fine = MeasurePublishedError(good, bounds);
  EXPECT_FALSE(fine.first_wrong_s.has_value());
  EXPECT_TRUE(CheckPublishedError(fine, bounds).pass);
  EXPECT_FALSE(CheckPublishedError(fine, bounds).failed_at_s.has_value());
}

TEST(PublishedError, TheGraceAfterAKidnapExcludesTheScansRightAfterIt) {
  const std::vector<UpdateRecord> run = {Scan(9.9, true, 0.1), Scan(10.0, true, 6.0),
                                         Scan(11.9, true, 6.0), Scan(12.0, true, 6.0),
                                         Scan(13.0, true, 0.1)};
  const PublishedErrorBounds bounds;  // 2 s
  const PublishedErrorFigures f = MeasurePublishedError(run, bounds, {10.0});
  EXPECT_EQ(f.grace_scans, 2);  // 10.0 and 11.9: [10, 12)
  EXPECT_EQ(f.published_scans, 3);
  EXPECT_EQ(f.wrong_published_scans, 1);  // 12.0 is judged
  EXPECT_THAT(CheckPublishedError(f, bounds).detail,
              HasSubstr("2 within 2.0 s after a kidnap not judged"));
  PublishedErrorBounds longer;
  longer.grace_after_kidnap = 3.0;
  EXPECT_TRUE(CheckPublishedError(MeasurePublishedError(run, longer, {10.0}), longer).pass);
  // Without the kidnap time every scan is judged.
  EXPECT_EQ(MeasurePublishedError(run, bounds).wrong_published_scans, 3);
}

TEST(PublishedError, NoPublishedScanGivesNoValues) {
  const std::vector<UpdateRecord> run = {Scan(0.1, false, std::nullopt), Scan(0.2, false, 1.0)};
  const PublishedErrorFigures f = MeasurePublishedError(run, PublishedErrorBounds{});
  EXPECT_EQ(f.published_scans, 0);
  EXPECT_FALSE(f.worst_error_m.has_value());
  EXPECT_FALSE(f.worst_angle_deg.has_value());
  EXPECT_FALSE(f.first_correct_s.has_value());
  EXPECT_EQ(f.p16_left_count, 0);
  const ExpectationResult r = CheckPublishedError(f, PublishedErrorBounds{});
  EXPECT_TRUE(r.pass);
  EXPECT_EQ(r.detail, "no published scan");
  Json j;
  AddPublishedErrorJson(f, j);
  EXPECT_EQ(JsonText(j),
            "{\"published_scans\":0,\"wrong_published_scans\":0,\"worst_published_error_m\":null,"
            "\"worst_published_angle_deg\":null,\"first_correct_publication_s\":null,"
            "\"p16_left_count\":0}");
  // Only wrong publications: still no first correct one.
  EXPECT_FALSE(MeasurePublishedError({Scan(0.1, true, 2.0)}, PublishedErrorBounds{})
                   .first_correct_s.has_value());
}

std::string Scenario(const std::string& name, const std::string& tail) {
  return testing_files::OfficeScenario(name, 3, tail);
}

std::string LoadError(const std::string& path) {
  return testing_files::InputErrorOf([](const std::string& p) { LoadRunScenario(p); }, path);
}

TEST(PublishedError, OnByDefaultOffWhenSaidAndStrictlyRead) {
  EXPECT_TRUE(LoadRunScenario(Scenario("pe0.yaml", "")).expect.published_error.has_value());
  const auto defaults =
      LoadRunScenario(Scenario("pe1.yaml", "expect: {converge_before: 2}\n")).expect;
  ASSERT_TRUE(defaults.published_error.has_value());
  EXPECT_EQ(defaults.published_error->max_below, 0.5);
  EXPECT_EQ(defaults.published_error->max_angle_below_deg, 10.0);
  EXPECT_EQ(defaults.published_error->grace_after_kidnap, 2.0);
  EXPECT_FALSE(LoadRunScenario(Scenario("pe2.yaml", "expect: {published_error: off}\n"))
                   .expect.published_error.has_value());
  const auto set = LoadRunScenario(Scenario("pe3.yaml",
                                            "expect:\n  published_error: {max_below: 0.3, "
                                            "max_angle_below_deg: 5, grace_after_kidnap: 0}\n"))
                       .expect.published_error;
  ASSERT_TRUE(set.has_value());
  EXPECT_EQ(set->max_below, 0.3);
  EXPECT_EQ(set->max_angle_below_deg, 5.0);
  EXPECT_EQ(set->grace_after_kidnap, 0.0);
  const std::string unknown =
      LoadError(Scenario("pe4.yaml", "expect:\n  published_error: {max_bellow: 0.3}\n"));
  EXPECT_THAT(unknown, HasSubstr("pe4.yaml:7:"));
  EXPECT_THAT(unknown, HasSubstr("expect.published_error.max_bellow: unknown key"));
  EXPECT_THAT(LoadError(Scenario("pe5.yaml", "expect:\n  published_error: {max_below: -1}\n")),
              HasSubstr("pe5.yaml:7:32: expect.published_error.max_below: expected a finite number "
                        "> 0, got '-1'"));
  EXPECT_THAT(
      LoadError(Scenario("pe6.yaml", "expect:\n  published_error: {max_angle_below_deg: 200}\n")),
      HasSubstr("expect.published_error.max_angle_below_deg: expected a number in (0, 180]"));
  const std::string word = LoadError(Scenario("pe7.yaml", "expect:\n  published_error: no\n"));
  EXPECT_THAT(word, HasSubstr("pe7.yaml:7:"));
  EXPECT_THAT(word, HasSubstr("expect.published_error: expected off or a mapping"));
  EXPECT_THAT(LoadError(Scenario("pe8.yaml", "expect:\n  published_error: [0.5, 10]\n")),
              HasSubstr("expect.published_error: expected a mapping of keys"));
}

TEST(PublishedError, TheClosedLoopChecksItWithTheKidnapTimes) {
  const RunScenario s = LoadRunScenario(
      Scenario("pe_kidnap.yaml", "events:\n  - {at: 1, kidnap: [10.0, 2.5, 90]}\n"));
  const RunResult r = RunClosedLoop(s);
  ASSERT_FALSE(r.checks.empty());
  EXPECT_EQ(r.checks.back().name, "published pose error < 0.50 m and < 10.0 deg");
  int before = 0, after = 0;  // P16 scans before the kidnap, and in the 2 s after it
  for (const LoopRecord& rec : r.records) {
    if (rec.step.source != PositionSource::kLocalizer) continue;
    (rec.time < 1.0 ? before : after) += 1;
  }
  EXPECT_GT(before, 0);
  EXPECT_EQ(r.published.published_scans, before);
  EXPECT_EQ(r.published.grace_scans, after);
  EXPECT_TRUE(r.checks.back().pass) << r.checks.back().detail;  // tracking before the kidnap
  RunScenario off = s;
  off.expect.published_error.reset();
  const RunResult unchecked = RunClosedLoop(off);
  EXPECT_EQ(unchecked.checks.size(), r.checks.size() - 1);
  EXPECT_EQ(unchecked.trace_hash, r.trace_hash);  // a check, not a change of the run
}

}  // namespace
}  // namespace dsloc
