// A localization block read from its own file (dsloc replay --localization): values over the
// defaults, strict keys, and the memory bound of the scan-informed spread.
// Source: scenarios/run_scenario.h (LoadLocalizerParams), scenarios/README.md.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "scenarios/run_scenario.h"
#include "tests/support/input_files.h"

namespace dsloc {
namespace {

using ::testing::HasSubstr;

LocalizerParams Load(const std::string& path) {
  return LoadLocalizerParams(path, LocalizerParams{}, DriveType::kDifferential);
}

TEST(LocalizationBlock, ReadsGivenKeysOverTheDefaults) {
  const LocalizerParams p = Load(testing_files::WriteTemp(
      "loc_ok.yaml", "thresholds: {corruption_percent: 80}\nlost_after_updates: 40\n"));
  EXPECT_DOUBLE_EQ(p.thresholds.corruption_percent, 80.0);
  EXPECT_EQ(p.lost_after_updates, 40);
  EXPECT_DOUBLE_EQ(p.thresholds.reliability_percent,
                   LocalizerParams{}.thresholds.reliability_percent);
}

TEST(LocalizationBlock, RayCasterAndLostLongPercent) {
  const LocalizerParams p = Load(testing_files::WriteTemp(
      "loc_caster.yaml", "ray_caster: range_image\nlost_long_percent: 25\n"));
  EXPECT_EQ(p.ray_caster, "range_image");
  EXPECT_DOUBLE_EQ(p.lost_long_percent, 25.0);
  EXPECT_DOUBLE_EQ(LocalizerParams{}.lost_long_percent, 20.0);
  const auto error = [](const std::string& name, const std::string& text) {
    return testing_files::InputErrorOf([](const std::string& path) { Load(path); },
                                       testing_files::WriteTemp(name, text));
  };
  EXPECT_THAT(error("loc_caster_bad.yaml", "ray_caster: lut\n"),
              HasSubstr("loc_caster_bad.yaml:1:13: ray_caster:"));
  EXPECT_THAT(error("loc_caster_bad.yaml", "ray_caster: lut\n"), HasSubstr("range_image"));
  EXPECT_THAT(error("loc_long_bad.yaml", "lost_long_percent: 120\n"),
              HasSubstr("loc_long_bad.yaml:1:20: lost_long_percent:"));
}

TEST(LocalizationBlock, RejectsUnknownKeysAndASpreadTooLargeForMemory) {
  const auto error = [](const std::string& name, const std::string& text) {
    return testing_files::InputErrorOf([](const std::string& p) { Load(p); },
                                       testing_files::WriteTemp(name, text));
  };
  EXPECT_THAT(error("loc_bad.yaml", "lost_after_update: 40\n"),
              HasSubstr("loc_bad.yaml:1:1: lost_after_update: unknown key"));
  EXPECT_THAT(error("loc_big.yaml", "samples: {global: 10000}\nspread_candidates: 500\n"),
              HasSubstr("loc_big.yaml:2:20: spread_candidates: expected at most 2000000 poses"));
  EXPECT_NO_THROW(Load(testing_files::WriteTemp(
      "loc_fine.yaml", "samples: {global: 10000}\nspread_candidates: 200\n")));
}

}  // namespace
}  // namespace dsloc
