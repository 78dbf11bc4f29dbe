// Scenario expectations: strict reading, marking order, windows, pose error, measures, fail times.
// Source: scenarios/expectations.h.
#include "scenarios/expectations.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>
#include <optional>

namespace dsloc {
namespace {

using ::testing::HasSubstr;

const std::vector<std::string> kPlaces = {"P1",  "P2",  "P3",  "P4",  "P5",  "P6",
                                          "P7",  "P8",  "P9",  "P10", "P11", "P12",
                                          "P13", "P14", "P15", "P16", "P17"};
const std::vector<std::vector<std::string>> kCategories = {{"P1", "P2"},
                                                           {"P3", "P4"},
                                                           {"P5", "P6"},
                                                           {"P7", "P8"},
                                                           {"P9", "P10", "P11"},
                                                           {"P12", "P13"},
                                                           {"P14", "P15", "P16", "P17"}};

Expectations Read(const std::string& text) {
  return ReadExpectations(YamlMap(YAML::Load(text), "s.yaml", "expect"), kPlaces, kCategories);
}

std::string ErrorOf(const std::string& text) {
  try {
    Read(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

UpdateRecord At(double t, std::vector<std::string> m, std::optional<double> err = std::nullopt,
                double corruption = 0.0) {
  UpdateRecord u;
  u.time = t;
  u.marking = std::move(m);
  u.position_error = err;
  if (err) u.position_angle_error = 0.01;
  u.corruption_percent = corruption;
  return u;
}

TEST(Expectations, RejectsUnknownPlacesAndImpossibleMarkings) {
  EXPECT_THAT(ErrorOf("markings: [{places: [P2, P18]}]"),
              HasSubstr("expect.markings[0].places: expected places of the localization net"));
  EXPECT_THAT(ErrorOf("markings:\n  - {places: [P2, P3]}\n  - {places: [P5, P6]}\n"),
              HasSubstr("s.yaml:3:14: expect.markings[1].places: expected a possible marking"));
  EXPECT_THAT(ErrorOf("markings: [{places: [P2], stay: maybe}]"), HasSubstr("true or false"));
  EXPECT_THAT(ErrorOf("markings: [{places: [P2], windw: [0, 1]}]"), HasSubstr("unknown key"));
  EXPECT_THAT(ErrorOf("measures: [{measure: corruption_percent}]"),
              HasSubstr("one of max_above, max_below"));
  EXPECT_THAT(ErrorOf("goals_reached_at_least: 0"),
              HasSubstr("goals_reached_at_least: expected an integer in [1, 1000000]"));
  EXPECT_EQ(Read("goals_reached_at_least: 3").goals_reached_at_least, 3);
  EXPECT_THAT(ErrorOf("measures: [{max_above: 50}]"),
              HasSubstr("expect.measures[0].measure: required key is missing"));
}

TEST(Expectations, SequenceMatchesInOrderOverTheDeduplicatedTimeline) {
  const Expectations e = Read(
      "markings:\n  - {places: [P6, P8]}\n  - {places: [P6, P7]}\n  - {places: [P5, P16], stay: "
      "true}\n");
  const std::vector<UpdateRecord> ok = {At(0, {"P6", "P8"}), At(1, {"P6", "P8"}),
                                        At(2, {"P6", "P7"}), At(3, {"P5", "P16"}),
                                        At(4, {"P5", "P16"})};
  auto r = CheckExpectations(e, ok);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_TRUE(r[0].pass) << r[0].detail;
  EXPECT_EQ(Timeline(ok).size(), 3u);
  // Out of order: P5/P16 before P6/P7 never matches after it.
  const std::vector<UpdateRecord> wrong = {At(0, {"P6", "P8"}), At(1, {"P5", "P16"}),
                                           At(2, {"P6", "P7"})};
  r = CheckExpectations(e, wrong);
  EXPECT_FALSE(r[0].pass);
  EXPECT_THAT(r[0].detail, HasSubstr("expected [P5,P16]"));
  // Reached but left: `stay` fails with the time it left.
  std::vector<UpdateRecord> left = ok;
  left.push_back(At(5, {"P6", "P17"}));
  r = CheckExpectations(e, left);
  EXPECT_FALSE(r[0].pass);
  EXPECT_THAT(r[0].detail, HasSubstr("left at 5.00 s"));
}

TEST(Expectations, TimeWindowsPoseErrorMeasuresAndConvergence) {
  const Expectations e = Read(
      "markings: [{places: [P16], window: [0, 2]}]\n"
      "pose_error: {final_below: 0.1, final_angle_below_deg: 3, max_below: 0.5, window: [1, 9]}\n"
      "converge_before: 2.5\n"
      "measures: [{measure: corruption_percent, max_above: 50, window: [0, 9]}]\n");
  const std::vector<UpdateRecord> run = {At(0, {"P17"}), At(1, {"P16"}, 0.3, 20),
                                         At(2, {"P16"}, 0.2, 60), At(3, {"P16"}, 0.05)};
  const auto r = CheckExpectations(e, run);
  ASSERT_EQ(r.size(), 6u);
  for (const auto& c : r) EXPECT_TRUE(c.pass) << c.name << ": " << c.detail;
  // The same run with the marking too late and a large final error.
  const std::vector<UpdateRecord> late = {At(0, {"P17"}), At(3, {"P16"}, 0.3, 40)};
  const auto bad = CheckExpectations(e, late);
  int failed = 0;
  for (const auto& c : bad) failed += c.pass ? 0 : 1;
  EXPECT_EQ(failed, 4);  // window, final error, converge_before, corruption peak
  EXPECT_DOUBLE_EQ(MaxPositionError(run, 0, 9), 0.3);
  EXPECT_DOUBLE_EQ(MaxPositionError(run, 1.5, 9), 0.2);
}

TEST(Expectations, AFailedCheckKnowsWhenItFailed) {
  const Expectations e = Read(
      "markings:\n  - {places: [P16], window: [0, 2]}\n  - {places: [P15], window: [2, 6]}\n"
      "pose_error: {final_below: 0.1, max_below: 0.5, window: [1, 9]}\n"
      "converge_before: 2.5\n"
      "never: [P13]\n"
      "measures:\n  - {measure: corruption_percent, max_below: 50, window: [0, 9]}\n"
      "  - {measure: corruption_percent, max_above: 90, window: [0, 7]}\n");
  const std::vector<UpdateRecord> run = {At(0, {"P17"}), At(3, {"P16"}, 0.3, 40),
                                         At(4, {"P13", "P16"}, 0.7, 60), At(5, {"P16"}, 0.9)};
  const auto r = CheckExpectations(e, run);
  std::map<std::string, std::optional<double>> at;
  for (const auto& c : r) {
    EXPECT_FALSE(c.pass) << c.name;
    at[c.name.substr(0, c.name.find(' '))] = c.failed_at_s;
  }
  EXPECT_EQ(at["marking"], 2.0);         // P16 had to come by 2 s
  EXPECT_EQ(at["never"], 4.0);           // the first update that marks P13
  EXPECT_EQ(at["final"], std::nullopt);  // judged at the end
  EXPECT_EQ(at["max"], 4.0);             // the first error >= 0.5 m in the window
  EXPECT_EQ(at["first"], 2.5);           // still not in P16 by then
  ASSERT_EQ(r.size(), 7u);
  EXPECT_EQ(r[5].failed_at_s, 4.0);  // corruption 60 >= 50: the first breach
  EXPECT_EQ(r[6].failed_at_s, 7.0);  // a peak above 90 never came: the window's end
  // A marking left after `stay` fails when it is left; a passed check carries no time.
  std::vector<UpdateRecord> left = run;
  left.push_back(At(6, {"P15"}, 0.2));
  const auto stay =
      CheckExpectations(Read("converge_before: 9\nmarkings: [{places: [P16], stay: true}]"), left);
  ASSERT_EQ(stay.size(), 2u);
  EXPECT_FALSE(stay[0].pass);
  EXPECT_EQ(stay[0].failed_at_s, 6.0) << stay[0].detail;
  EXPECT_TRUE(stay[1].pass);
  EXPECT_EQ(stay[1].failed_at_s, std::nullopt);
}

TEST(Expectations, NeverNamesTheFirstUpdateThatMarksAForbiddenPlace) {
  EXPECT_THAT(ErrorOf("never: [P17, P18]"),
              HasSubstr("expect.never: expected places of the localization net"));
  EXPECT_THAT(ErrorOf("never: []"), HasSubstr("expect.never"));
  const Expectations e = Read("never: [P6, P17]");
  ASSERT_EQ(e.never, (std::vector<std::string>{"P6", "P17"}));
  const std::vector<UpdateRecord> kept = {At(0, {"P5", "P16"}, 0.1), At(1, {"P5", "P15"}, 0.2),
                                          At(2, {"P5", "P16"}, 0.1)};
  auto r = CheckExpectations(e, kept);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].name, "never [P6,P17]");
  EXPECT_TRUE(r[0].pass) << r[0].detail;
  EXPECT_EQ(r[0].detail, "none in 3 updates");
  std::vector<UpdateRecord> lost = kept;
  lost.push_back(At(3, {"P6", "P17"}));
  lost.push_back(At(4, {"P5", "P17"}));
  r = CheckExpectations(e, lost);
  EXPECT_FALSE(r[0].pass);
  EXPECT_EQ(r[0].detail, "P6 at 3.00 s in [P6,P17], 2 updates in all");
  EXPECT_TRUE(Read("markings: [{places: [P16]}]").never.empty());
}

TEST(Expectations, NotWorseThanAlwaysUpdateTakesATieMarginAndExcludesBeats) {
  EXPECT_FALSE(Read("beats_always_update: true").not_worse_tie_m.has_value());
  EXPECT_EQ(Read("not_worse_than_always_update: {}").not_worse_tie_m, 0.0);
  EXPECT_EQ(Read("not_worse_than_always_update: {tie_within: 0.001}").not_worse_tie_m, 0.001);
  EXPECT_THAT(ErrorOf("not_worse_than_always_update: {tie_within: -1}"),
              HasSubstr("expect.not_worse_than_always_update.tie_within: expected"));
  EXPECT_THAT(ErrorOf("not_worse_than_always_update: {tie: 0.001}"), HasSubstr("unknown key"));
  EXPECT_THAT(ErrorOf("not_worse_than_always_update: true"),
              HasSubstr("expect.not_worse_than_always_update"));
  EXPECT_THAT(ErrorOf("beats_always_update: true\nnot_worse_than_always_update: {}"),
              HasSubstr("either it or beats_always_update, not both"));
}

}  // namespace
}  // namespace dsloc
