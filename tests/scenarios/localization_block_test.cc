// A localization block read from its own file (dsloc replay --localization): values over the
// defaults, every key of the table read through it (round trip, strict errors), and the memory
// bound of the scan-informed spread.
// Source: scenarios/run_scenario.h (LoadLocalizerParams), scenarios/README.md.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>

#include "core/localizer/localizer_key_text.h"
#include "scenarios/run_scenario.h"
#include "tests/core/localizer/key_test_values.h"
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
  EXPECT_EQ(p.lost.lost_after_updates, 40);
  EXPECT_DOUBLE_EQ(p.thresholds.reliability_percent,
                   LocalizerParams{}.thresholds.reliability_percent);
}

TEST(LocalizationBlock, RayCasterAndLostLongPercent) {
  const LocalizerParams p = Load(testing_files::WriteTemp(
      "loc_caster.yaml", "ray_caster: range_image\nlost_long_percent: 25\n"));
  EXPECT_EQ(p.ray_caster, "range_image");
  EXPECT_DOUBLE_EQ(p.lost.lost_long_percent, 25.0);
  EXPECT_DOUBLE_EQ(LocalizerParams{}.lost.lost_long_percent, 20.0);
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

// `key: value` as a block line; "a.b" is written inside the mapping `a`.
std::string YamlLine(const LocalizerKey& k, const std::string& value) {
  const std::string name(k.name);
  const std::size_t dot = name.find('.');
  if (dot == std::string::npos) return name + ": " + value + "\n";
  return name.substr(0, dot) + ": {" + name.substr(dot + 1) + ": " + value + "}\n";
}

LocalizerParams Drive(const std::string& path, DriveType drive) {
  return LoadLocalizerParams(path, LocalizerParams{}, drive);
}

TEST(LocalizationBlock, AnEmptyBlockKeepsEveryDefault) {
  const LocalizerParams p = Load(testing_files::WriteTemp("loc_empty.yaml", "{}\n"));
  for (const LocalizerKey& k : LocalizerKeys()) {
    EXPECT_EQ(k.get(p), KeyDefault(k)) << k.name;
  }
}

TEST(LocalizationBlock, EveryKeyOfTheTableRoundTripsThroughYaml) {
  std::string all;
  for (const LocalizerKey& k : LocalizerKeys()) {
    const double v = testing_keys::OtherValue(k);
    const std::string line = YamlLine(k, FormatKeyValue(k, v));
    const LocalizerParams p = Load(testing_files::WriteTemp("loc_one.yaml", line));
    EXPECT_DOUBLE_EQ(k.get(p), v) << line;
    for (const LocalizerKey& other : LocalizerKeys()) {
      if (&other != &k) {
        EXPECT_EQ(other.get(p), KeyDefault(other)) << line << other.name;
      }
    }
    if (k.name.find('.') == std::string_view::npos) all += line;
  }
  // The undotted keys together, as one block.
  const LocalizerParams p = Load(testing_files::WriteTemp("loc_all.yaml", all));
  for (const LocalizerKey& k : LocalizerKeys()) {
    if (k.name.find('.') == std::string_view::npos) {
      EXPECT_DOUBLE_EQ(k.get(p), testing_keys::OtherValue(k)) << k.name;
    }
  }
}

TEST(LocalizationBlock, EveryKeyRejectsNonFiniteAndOutOfRangeValuesWithItsPath) {
  for (const LocalizerKey& k : LocalizerKeys()) {
    std::vector<std::string> bad = {"[1, 2]", "abc"};
    if (k.type == KeyType::kNumber || k.type == KeyType::kInteger) {
      bad.push_back(".nan");
      bad.push_back(".inf");
      bad.push_back(FormatKeyValue(k, k.range.lo_open ? k.range.lo : k.range.lo - 1));
      if (k.range.hi < 1e300) bad.push_back(FormatKeyValue(k, k.range.hi + 1));
    }
    if (k.type == KeyType::kInteger) {
      bad.push_back(std::to_string(static_cast<long long>(k.range.lo)) + ".5");
    }
    for (const std::string& value : bad) {
      const std::string line = YamlLine(k, value);
      const std::string column =
          std::to_string(line.find(value) + 1);  // the value's column on line 1
      const std::string e =
          testing_files::InputErrorOf([](const std::string& path) { Load(path); },
                                      testing_files::WriteTemp("loc_bad_key.yaml", line));
      if (value == "[1, 2]") {
        EXPECT_THAT(e, HasSubstr("loc_bad_key.yaml:1:" + column + ": " + std::string(k.name) +
                                 ": expected "))
            << line;
      } else {
        EXPECT_THAT(e, HasSubstr("loc_bad_key.yaml:1:" + column + ": " + std::string(k.name) +
                                 ": expected " + DescribeKeyRange(k) + ", got '" + value + "'"))
            << line;
      }
    }
  }
}

TEST(LocalizationBlock, MotionNoiseDependsOnTheDrive) {
  const std::string four =
      testing_files::WriteTemp("loc_noise4.yaml", "motion_noise: [1, 2, 3, 4]\n");
  EXPECT_EQ(std::get<DiffDriveNoise>(Drive(four, DriveType::kDifferential).motion).alpha4, 4.0);
  EXPECT_THAT(testing_files::InputErrorOf(
                  [](const std::string& path) { Drive(path, DriveType::kOmni); }, four),
              HasSubstr("loc_noise4.yaml:1:15: motion_noise: expected a list of 5 numbers"));
}

// The example `localization:` block of scenarios/README.md is a valid block.
TEST(LocalizationBlock, TheReadmeExampleLoads) {
  std::ifstream in(std::string(DSLOC_SOURCE_DIR) + "/scenarios/README.md");
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  const std::size_t b = s.find("```yaml\nlocalization:");
  ASSERT_NE(b, std::string::npos);
  const std::size_t e = s.find("```", b + 3);
  const YAML::Node example = YAML::Load(s.substr(b + 7, e - b - 7));
  YAML::Emitter out;
  out << example["localization"];
  EXPECT_NO_THROW(Load(testing_files::WriteTemp("loc_readme.yaml", out.c_str())));
}

}  // namespace
}  // namespace dsloc
