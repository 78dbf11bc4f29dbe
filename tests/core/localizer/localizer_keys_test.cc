// The table of localization keys: defaults equal the struct's, ranges reject out-of-range and
// non-finite values, set/get round trips, and scenarios/README.md holds the generated list.
// Source: core/localizer/localizer_keys.h.
#include "core/localizer/localizer_keys.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "core/localizer/localizer_key_text.h"
#include "tests/core/localizer/key_test_values.h"

namespace dsloc {
namespace {

using ::testing::HasSubstr;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// Every key's value read back from p, in table order.
std::vector<double> Values(const LocalizerParams& p) {
  std::vector<double> v;
  for (const LocalizerKey& k : LocalizerKeys()) v.push_back(k.get(p));
  return v;
}

TEST(LocalizerKeys, NamesAreUniqueAndDottedKeysAreGroupedByTheirMapping) {
  std::set<std::string_view> names, closed_groups;
  std::string_view group;
  for (const LocalizerKey& k : LocalizerKeys()) {
    EXPECT_TRUE(names.insert(k.name).second) << k.name;
    EXPECT_FALSE(k.doc.empty()) << k.name;
    const auto dot = k.name.find('.');
    const std::string_view g = dot == std::string_view::npos ? "" : k.name.substr(0, dot);
    if (g != group) {
      if (!group.empty()) closed_groups.insert(group);
      EXPECT_EQ(closed_groups.count(g), 0u) << k.name << ": the reader takes a mapping once";
      group = g;
    }
    EXPECT_EQ(FindLocalizerKey(k.name), &k);
  }
  EXPECT_EQ(FindLocalizerKey("counts.variance_m2"), nullptr);
  EXPECT_EQ(FindLocalizerKey("thresholds.bogus"), nullptr);
}

TEST(LocalizerKeys, DefaultsAreTheStructDefaultsAndValid) {
  const LocalizerParams d;
  for (const LocalizerKey& k : LocalizerKeys()) {
    EXPECT_EQ(CheckKeyValue(k, KeyDefault(k)), "") << k.name;
    // Writing the default back changes nothing, not even by one ulp (degree keys included).
    LocalizerParams p;
    k.set(p, KeyDefault(k));
    EXPECT_EQ(Values(p), Values(d)) << k.name;
  }
  EXPECT_EQ(d.roughening_theta, 0.002);
  EXPECT_EQ(d.update_min_rotation, 0.10);
  EXPECT_EQ(d.initial_sd_theta, 0.08);
  // The paper's values (Sec. III) and the documented defaults of the list.
  const auto def = [](std::string_view n) { return KeyDefault(*FindLocalizerKey(n)); };
  EXPECT_EQ(def("thresholds.variance_m2"), 30.0);
  EXPECT_EQ(def("thresholds.reliability_percent"), 50.0);
  EXPECT_EQ(def("thresholds.corruption_percent"), 50.0);
  EXPECT_EQ(def("thresholds.range_error_fraction"), 0.10);
  EXPECT_EQ(def("samples.global"), 1000.0);
  EXPECT_EQ(def("samples.local"), 300.0);
  EXPECT_EQ(def("risf_floor"), 0.05);
  EXPECT_EQ(def("ray_caster"), 1.0);  // marching
  EXPECT_EQ(def("status_switching"), 1.0);
}

TEST(LocalizerKeys, RangesRejectOutOfRangeAndNonFiniteValues) {
  for (const LocalizerKey& k : LocalizerKeys()) {
    for (const double bad : {kNan, kInf, -kInf}) {
      EXPECT_EQ(CheckKeyValue(k, bad), "a finite number") << k.name;
    }
    switch (k.type) {
      case KeyType::kNumber:
      case KeyType::kInteger:
        EXPECT_EQ(CheckKeyValue(k, k.range.lo_open ? k.range.lo : k.range.lo - 1),
                  DescribeKeyRange(k))
            << k.name;
        if (k.range.hi < 1e300) {
          EXPECT_EQ(CheckKeyValue(k, k.range.hi + 1), DescribeKeyRange(k)) << k.name;
          EXPECT_EQ(CheckKeyValue(k, k.range.hi), "") << k.name;
        }
        if (k.type == KeyType::kInteger) {
          EXPECT_EQ(CheckKeyValue(k, k.range.lo + 0.5), DescribeKeyRange(k)) << k.name;
        }
        break;
      case KeyType::kBool:
        EXPECT_EQ(CheckKeyValue(k, 0.5), "0 or 1 (false or true)");
        EXPECT_EQ(CheckKeyValue(k, 2), "0 or 1 (false or true)");
        break;
      case KeyType::kChoice:
        EXPECT_NE(CheckKeyValue(k, -1), "");
        EXPECT_NE(CheckKeyValue(k, static_cast<double>(k.choices.size())), "");
        EXPECT_NE(CheckKeyValue(k, 0.5), "");
        break;
    }
  }
  const LocalizerKey& c = *FindLocalizerKey("thresholds.corruption_percent");
  EXPECT_EQ(CheckKeyValue(c, 100.5), "a number in [0, 100]");
  EXPECT_EQ(DescribeKeyRange(*FindLocalizerKey("thresholds.range_error_fraction")),
            "a number in (0, 1]");
  EXPECT_EQ(DescribeKeyRange(*FindLocalizerKey("thresholds.variance_m2")), "a finite number > 0");
  EXPECT_EQ(DescribeKeyRange(*FindLocalizerKey("samples.global")), "an integer in [10, 100000]");
  EXPECT_EQ(CheckKeyValue(*FindLocalizerKey("ray_caster"), 4),
            "an index in [0, 3] (0 exact, 1 marching, 2 strip_table, 3 range_image)");
}

TEST(LocalizerKeys, EveryKeyWritesItsOwnFieldAndReadsItBack) {
  const std::vector<double> defaults = Values(LocalizerParams{});
  const auto& keys = LocalizerKeys();
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const LocalizerKey& k = keys[i];
    const double v = testing_keys::OtherValue(k);
    ASSERT_EQ(CheckKeyValue(k, v), "") << k.name;
    LocalizerParams p;
    k.set(p, v);
    std::vector<double> want = defaults;
    want[i] = v;
    const std::vector<double> got = Values(p);
    for (std::size_t j = 0; j < keys.size(); ++j) {
      EXPECT_DOUBLE_EQ(got[j], want[j]) << "set " << k.name << ", read " << keys[j].name;
    }
  }
  LocalizerParams p;
  FindLocalizerKey("thresholds.corruption_percent")->set(p, 65);
  EXPECT_EQ(p.thresholds.corruption_percent, 65.0);
  FindLocalizerKey("roughening_deg")->set(p, 1.0);
  EXPECT_DOUBLE_EQ(p.roughening_theta, 3.14159265358979323846 / 180.0);
  FindLocalizerKey("ray_caster")->set(p, 3);
  EXPECT_EQ(p.ray_caster, "range_image");
  FindLocalizerKey("risf_floor")->set(p, 0.02);
  EXPECT_EQ(p.similarity.risf.floor, 0.02);
}

TEST(LocalizerKeys, SpreadBoundIsCheckedOnTheProduct) {
  LocalizerParams p;
  p.counts.global_samples = 10000;
  p.spread_candidates = 200;
  EXPECT_EQ(CheckSpreadBound(p), "");
  p.spread_candidates = 201;
  EXPECT_EQ(CheckSpreadBound(p), "at most 2000000 poses per spread with samples.global = 10000");
}

TEST(LocalizerKeys, TheReadmeListIsTheGeneratedOne) {
  std::ifstream in(std::string(DSLOC_SOURCE_DIR) + "/scenarios/README.md");
  ASSERT_TRUE(in) << "scenarios/README.md";
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  const std::string begin = "<!-- localization keys: generated by `dsloc keys --markdown` -->\n";
  const std::string end = "<!-- end of localization keys -->";
  const std::size_t b = s.find(begin), e = s.find(end);
  ASSERT_NE(b, std::string::npos);
  ASSERT_NE(e, std::string::npos);
  EXPECT_EQ(s.substr(b + begin.size(), e - b - begin.size()), LocalizerKeysMarkdown())
      << "regenerate the list with `dsloc keys --markdown`";
  for (const LocalizerKey& k : LocalizerKeys()) {
    EXPECT_THAT(LocalizerKeysText(), HasSubstr(std::string(k.name) + " ")) << k.name;
  }
}

}  // namespace
}  // namespace dsloc
