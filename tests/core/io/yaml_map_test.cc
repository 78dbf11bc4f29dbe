// YamlMap: typed getters; errors for unknown, duplicate, missing, mistyped, out-of-range keys.
// Source: core/io/yaml_map.h.
#include "core/io/yaml_map.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace dsloc {
namespace {

using ::testing::HasSubstr;

YamlMap Parse(const std::string& text) { return YamlMap(YAML::Load(text), "test.yaml", ""); }

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(YamlMap, ReadsTypedValues) {
  YamlMap m = Parse("mass: 80\nname: jinny\npoint: [1.5, -2]\nflag: true\n");
  EXPECT_DOUBLE_EQ(m.Number("mass", Range::Positive()), 80.0);
  EXPECT_EQ(m.String("name"), "jinny");
  EXPECT_DOUBLE_EQ(m.Point("point").y, -2.0);
  EXPECT_TRUE(m.BoolOr("flag", false));
  EXPECT_DOUBLE_EQ(m.NumberOr("absent", 3.0), 3.0);
  EXPECT_NO_THROW(m.Finish());
}

TEST(YamlMap, UnknownKeyNamesFileLineAndKey) {
  YamlMap m = Parse("mass: 80\nmas: 3\n");
  m.Number("mass");
  EXPECT_THAT(ErrorOf([&] { m.Finish(); }), HasSubstr("test.yaml:2:1: mas: unknown key"));
}

TEST(YamlMap, UnknownKeyListsOptionalSectionsThatAreAbsent) {
  YamlMap m = Parse("mass: 80\nthreshold: {a: 1}\n");
  m.Number("mass");
  EXPECT_FALSE(m.Has("thresholds"));  // an optional section, looked up but absent
  EXPECT_THAT(ErrorOf([&] { m.Finish(); }),
              HasSubstr("threshold: unknown key (known keys: mass, thresholds)"));
}

TEST(YamlMap, RejectsWrongTypeNegativeAndNonFinite) {
  YamlMap m = Parse("a: fast\nb: -1\nc: .inf\nd: .nan\nsub: {x: [1, 2, 3]}\n");
  EXPECT_THAT(ErrorOf([&] { m.Number("a"); }),
              HasSubstr("a: expected a finite number, got 'fast'"));
  EXPECT_THAT(ErrorOf([&] { m.Number("b", Range::Positive()); }), HasSubstr("> 0, got '-1'"));
  EXPECT_THAT(ErrorOf([&] { m.Number("c"); }), HasSubstr("3:4: c: expected a finite number"));
  EXPECT_THAT(ErrorOf([&] { m.Number("d"); }), HasSubstr("d: expected"));
  YamlMap sub = m.Map("sub");
  EXPECT_THAT(ErrorOf([&] { sub.Point("x"); }), HasSubstr("sub.x: expected a list of 2 numbers"));
}

TEST(YamlMap, RejectsDuplicateAndNonScalarKeys) {
  YamlMap dup = Parse("seed: 1\nseed: 2\n");
  dup.Seed("seed", 0);
  EXPECT_THAT(ErrorOf([&] { dup.Finish(); }), HasSubstr("test.yaml:2:1: seed: duplicate key"));
  YamlMap odd = Parse("? [a, b]\n: 1\n");
  EXPECT_THAT(ErrorOf([&] { odd.Finish(); }), HasSubstr("expected a plain key"));
}

TEST(YamlMap, MissingRequiredKey) {
  YamlMap m = Parse("a: 1\n");
  EXPECT_THAT(ErrorOf([&] { m.String("robot"); }), HasSubstr("robot: required key is missing"));
}

TEST(YamlMap, MissingFileAndMalformedYaml) {
  EXPECT_THAT(ErrorOf([] { YamlMap::LoadFile("/nonexistent/x.yaml"); }),
              HasSubstr("/nonexistent/x.yaml: cannot open file"));
  EXPECT_THAT(ErrorOf([] { YamlMap(YAML::Load("[1, 2]"), "f.yaml", ""); }),
              HasSubstr("expected a mapping"));
}

TEST(YamlMap, ChoiceListsAllowedValues) {
  YamlMap m = Parse("drive: tracked\n");
  EXPECT_THAT(ErrorOf([&] {
                m.Choice("drive", {"diff", "omni"}, "diff");
              }),
              HasSubstr("expected one of {diff, omni}, got 'tracked'"));
}

}  // namespace
}  // namespace dsloc
