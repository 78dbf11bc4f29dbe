// The YAML net loader: a valid net read whole, and each malformed net refused at its file:line:col.
// Source: core/io/petri_net_yaml.h.
#include "core/io/petri_net_yaml.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/io/input_error.h"

namespace dsloc {
namespace {

using ::testing::HasSubstr;

std::string ErrorOf(const std::string& text) {
  try {
    ParsePetriNetYaml(text, "net.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

// A valid two-category net; each test breaks one line of it.
const char* const kHeader =
    "net: small\n"
    "categories:\n"
    "  - {id: s, label: switch}\n"
    "  - {id: a, label: action}\n"
    "places:\n"
    "  - {id: S0, category: s, tokens: 1}\n"
    "  - {id: S1, category: s}\n"
    "  - {id: A0, category: a, tokens: 1}\n"
    "  - {id: A1, category: a}\n"
    "transitions:\n";

std::string Net(const std::string& transitions) { return kHeader + transitions; }

TEST(PetriNetYaml, LoadsPlacesCategoriesArcsAndMarking) {
  const LoadedPetriNet n = ParsePetriNetYaml(
      Net("  - {id: on, paper: t1, event: go, in: {S0: 1}, out: {S1: 1}}\n"
          "  - {id: act, label: follow, in: {A0: 1}, out: {A1: 1}, read: {S1: 2}}\n"),
      "net.yaml");
  EXPECT_EQ(n.net.name(), "small");
  ASSERT_EQ(n.net.transitions().size(), 2u);
  const Transition& on = n.net.transitions()[0];
  EXPECT_EQ(on.paper, "t1");
  EXPECT_EQ(on.event, "go");
  const Transition& act = n.net.transitions()[1];
  EXPECT_FALSE(act.external());
  EXPECT_EQ(act.label, "follow");
  EXPECT_EQ(act.reads, (std::vector<Arc>{{1, 2}}));
  EXPECT_EQ(n.net.categories()[1].places, (std::vector<int>{2, 3}));
  EXPECT_EQ(n.initial.ToString(n.net), "{S0,A0}");
}

TEST(PetriNetYaml, UnknownPlaceInAnArc) {
  EXPECT_THAT(ErrorOf(Net("  - {id: on, in: {S0: 1}, out: {S9: 1}}\n")),
              HasSubstr("net.yaml:11:33: transitions[0].out.S9: unknown place 'S9' (places: A0, "
                        "A1, S0, S1)"));
}

TEST(PetriNetYaml, DuplicateNames) {
  EXPECT_THAT(ErrorOf(Net("  - {id: on, in: {S0: 1}, out: {S1: 1}}\n"
                          "  - {id: on, in: {S1: 1}, out: {S0: 1}}\n")),
              HasSubstr("net.yaml:12:10: transitions[1].id: duplicate id 'on'"));
  EXPECT_THAT(ErrorOf(Net("  - {id: S1, in: {S0: 1}, out: {S1: 1}}\n")),
              HasSubstr("net.yaml:11:10: transitions[0].id: duplicate id 'S1'"));
  EXPECT_THAT(ErrorOf("net: x\ncategories:\n  - {id: s}\n  - {id: s}\nplaces: [{id: P}]\n"),
              HasSubstr("net.yaml:4:10: categories[1].id: duplicate category id 's'"));
  EXPECT_THAT(ErrorOf(Net("  - {id: on, in: {S0: 1, S0: 2}, out: {S1: 1}}\n")),
              HasSubstr("transitions[0].in.S0: place 'S0' listed twice"));
}

TEST(PetriNetYaml, CategoryTokenCounts) {
  const std::string two =
      "net: x\ncategories: [{id: s}]\nplaces:\n  - {id: P, category: s, tokens: 1}\n"
      "  - {id: Q, category: s, tokens: 1}\n";
  EXPECT_THAT(ErrorOf(two), HasSubstr("net.yaml:2:19: categories[0].id: category s holds 2 "
                                      "initial tokens (P=1, Q=1), expected exactly one"));
  const std::string none = "net: x\ncategories: [{id: s}]\nplaces: [{id: P, category: s}]\n";
  EXPECT_THAT(ErrorOf(none), HasSubstr("category s holds 0 initial tokens, expected exactly one"));
  const std::string empty =
      "net: x\ncategories: [{id: s}, {id: e}]\n"
      "places: [{id: P, category: s, tokens: 1}]\n";
  EXPECT_THAT(ErrorOf(empty), HasSubstr("2:28: categories[1].id: category e has no places"));
  EXPECT_THAT(ErrorOf("net: x\ncategories: [{id: s}]\nplaces: [{id: P, category: t}]\n"),
              HasSubstr("3:28: places[0].category: unknown category 't' (categories: s)"));
}

TEST(PetriNetYaml, NonPositiveOrNonIntegerWeightsAndTokens) {
  EXPECT_THAT(
      ErrorOf(Net("  - {id: on, in: {S0: 0}, out: {S1: 1}}\n")),
      HasSubstr("net.yaml:11:23: transitions[0].in.S0: expected an integer in [1, 1000000], "
                "got '0'"));
  EXPECT_THAT(ErrorOf(Net("  - {id: on, in: {S0: -2}, out: {S1: 1}}\n")),
              HasSubstr("transitions[0].in.S0: expected an integer in [1, 1000000], got '-2'"));
  EXPECT_THAT(ErrorOf(Net("  - {id: on, in: {S0: 1}, out: {S1: 1.5}}\n")),
              HasSubstr("transitions[0].out.S1: expected an integer"));
  EXPECT_THAT(ErrorOf("net: x\nplaces: [{id: P, tokens: -1}]\n"),
              HasSubstr("2:26: places[0].tokens: expected an integer in [0, 1000000], got '-1'"));
}

TEST(PetriNetYaml, StructuralProblems) {
  EXPECT_THAT(ErrorOf(Net("  - {id: leak, in: {S0: 1}}\n")),
              HasSubstr("net.yaml:11:10: transitions[0].id: transition leak changes the token "
                        "count of category s by -1"));
  EXPECT_THAT(ErrorOf(Net("  - {id: loop, in: {S0: 1}, out: {S1: 1}, read: {S0: 1}}\n")),
              HasSubstr("transitions[0].read: place S0 is read and also consumed or produced"));
  EXPECT_THAT(ErrorOf(Net("  - {id: idle, read: {S0: 1}}\n")),
              HasSubstr("transitions[0].in: expected at least one input or output arc"));
  EXPECT_THAT(ErrorOf(Net("  - {id: on, in: [S0], out: {S1: 1}}\n")),
              HasSubstr("transitions[0].in: expected a mapping of keys, got a list"));
}

TEST(PetriNetYaml, UnknownKeysMissingKeysAndBadYaml) {
  EXPECT_THAT(ErrorOf(Net("  - {id: on, in: {S0: 1}, out: {S1: 1}, guard: x}\n")),
              HasSubstr("net.yaml:11:41: transitions[0].guard: unknown key"));
  EXPECT_THAT(
      ErrorOf(std::string(kHeader) + "  - {id: on, in: {S0: 1}, out: {S1: 1}}\ncolour: red\n"),
      HasSubstr("net.yaml:12:1: colour: unknown key"));
  EXPECT_THAT(ErrorOf("categories: []\nplaces: [{id: P}]\n"),
              HasSubstr("net: required key is missing"));
  EXPECT_THAT(ErrorOf("net: x\nplaces: []\n"), HasSubstr("places: expected a non-empty list"));
  EXPECT_THAT(ErrorOf("net: x\nplaces: [{id: P}\n"), HasSubstr("net.yaml:3:1: malformed YAML"));
  EXPECT_THAT(ErrorOf(""), HasSubstr("net.yaml: empty file"));
}

TEST(PetriNetYaml, FileLoadingNamesThePath) {
  EXPECT_THROW(LoadPetriNetYamlFile("/nonexistent/net.yaml"), InputError);
  const LoadedPetriNet n =
      LoadPetriNetYamlFile(std::string(DSLOC_SOURCE_DIR) + "/core/petri/localization_net.yaml");
  EXPECT_EQ(n.net.name(), "dsloc_localization");
  EXPECT_EQ(n.net.places().size(), 17u);
}

}  // namespace
}  // namespace dsloc
