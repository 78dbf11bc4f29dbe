// PetriNet: id and category lookup; bad ids, arcs and categories refused; unbalanced transitions.
// Source: core/petri/petri_net.h.
#include "core/petri/petri_net.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/petri/petri_error.h"

namespace dsloc {
namespace {

using ::testing::HasSubstr;

std::vector<Place> TwoPlaces() { return {{"A", "a"}, {"B", "b"}}; }

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const PetriNetError& e) {
    return e.what();
  }
  return "no error";
}

TEST(PetriNet, LooksUpIdsAndCategories) {
  const PetriNet net("n", TwoPlaces(), {{"c", "", {1, 0}}},
                     {{"t", "t1", "", "", {{0, 1}}, {{1, 1}}, {}}});
  EXPECT_EQ(net.PlaceIndex("B"), 1);
  EXPECT_EQ(net.PlaceIndex("Z"), std::nullopt);
  EXPECT_EQ(net.TransitionIndex("t"), 0);
  EXPECT_EQ(net.CategoryIndex("c"), 0);
  EXPECT_EQ(net.CategoryOf(0), 0);
  EXPECT_THAT(ErrorOf([&] { net.PlaceAt("Z"); }), HasSubstr("no place 'Z'"));
  EXPECT_THAT(ErrorOf([&] { net.TransitionAt("u"); }), HasSubstr("no transition 'u'"));
  EXPECT_TRUE(net.UnbalancedTransitions().empty());
}

TEST(PetriNet, RejectsDuplicateIdsAcrossPlacesAndTransitions) {
  EXPECT_THAT(ErrorOf([] {
                PetriNet("n", {{"A", ""}, {"A", ""}}, {}, {});
              }),
              HasSubstr("duplicate id 'A'"));
  EXPECT_THAT(ErrorOf([] {
                PetriNet("n", TwoPlaces(), {}, {{"A", "", "", "", {{0, 1}}, {}, {}}});
              }),
              HasSubstr("duplicate id 'A' (transition)"));
}

TEST(PetriNet, RejectsBadArcs) {
  EXPECT_THAT(ErrorOf([] {
                PetriNet("n", TwoPlaces(), {}, {{"t", "", "", "", {{5, 1}}, {}, {}}});
              }),
              HasSubstr("unknown place index 5"));
  EXPECT_THAT(ErrorOf([] {
                PetriNet("n", TwoPlaces(), {}, {{"t", "", "", "", {{0, 0}}, {}, {}}});
              }),
              HasSubstr("weight 0, expected > 0"));
  EXPECT_THAT(ErrorOf([] {
                PetriNet("n", TwoPlaces(), {}, {{"t", "", "", "", {{0, 1}, {0, 2}}, {}, {}}});
              }),
              HasSubstr("appears twice"));
  EXPECT_THAT(ErrorOf([] {
                PetriNet("n", TwoPlaces(), {}, {{"t", "", "", "", {{0, 1}}, {}, {{0, 1}}}});
              }),
              HasSubstr("both read and consumed"));
}

TEST(PetriNet, RejectsBadCategories) {
  EXPECT_THAT(ErrorOf([] {
                PetriNet("n", TwoPlaces(), {{"c", "", {}}}, {});
              }),
              HasSubstr("category c has no places"));
  EXPECT_THAT(ErrorOf([] {
                PetriNet("n", TwoPlaces(), {{"c", "", {0}}, {"d", "", {0, 1}}}, {});
              }),
              HasSubstr("place A is in categories c and d"));
  EXPECT_THAT(ErrorOf([] {
                PetriNet("n", TwoPlaces(), {{"c", "", {0}}, {"c", "", {1}}}, {});
              }),
              HasSubstr("duplicate category id 'c'"));
}

TEST(PetriNet, ReportsTransitionsThatLeakCategoryTokens) {
  const PetriNet net("n", TwoPlaces(), {{"c", "", {0, 1}}},
                     {{"ok", "", "", "", {{0, 1}}, {{1, 1}}, {}},
                      {"leak", "", "", "", {{0, 1}}, {}, {}},
                      {"dup", "", "", "", {{0, 1}}, {{1, 2}}, {}}});
  const auto v = net.UnbalancedTransitions();
  ASSERT_EQ(v.size(), 2u);
  EXPECT_THAT(v[0], HasSubstr("leak changes the token count of category c by -1"));
  EXPECT_THAT(v[1], HasSubstr("dup changes the token count of category c by 1"));
}

}  // namespace
}  // namespace dsloc
