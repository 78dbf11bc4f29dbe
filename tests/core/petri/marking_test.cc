// Markings: built from place names, formatted, and the one-token-per-category check's messages.
// Source: core/petri/marking.h.
#include "core/petri/marking.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/petri/petri_error.h"

namespace dsloc {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

PetriNet ThreePlaces() {
  return PetriNet("n", {{"P1", ""}, {"P2", ""}, {"P10", ""}}, {{"s", "", {0, 1}}}, {});
}

TEST(Marking, OfPlacesAndFormatting) {
  const PetriNet net = ThreePlaces();
  const Marking m = Marking::OfPlaces(net, {"P10", "P2", "P10"});
  EXPECT_EQ(m.tokens(), (std::vector<int>{0, 1, 2}));
  EXPECT_THAT(m.MarkedPlaces(net), ElementsAre("P2", "P10"));
  EXPECT_EQ(m.ToString(net), "{P2,P10*2}");
  EXPECT_EQ(Marking(std::vector<int>{0, 0, 0}).ToString(net), "{}");
  EXPECT_THROW(Marking::OfPlaces(net, {"P7"}), PetriNetError);
}

TEST(Marking, CategoryViolationsNameTheCategoryAndPlaces) {
  const PetriNet net = ThreePlaces();
  EXPECT_TRUE(CategoryViolations(net, Marking({1, 0, 5})).empty());  // P10 is in no category
  const auto two = CategoryViolations(net, Marking({1, 1, 0}));
  ASSERT_EQ(two.size(), 1u);
  EXPECT_THAT(two[0], HasSubstr("category s holds 2 tokens, expected exactly 1 (P1=1, P2=1)"));
  const auto none = CategoryViolations(net, Marking({0, 0, 1}));
  ASSERT_EQ(none.size(), 1u);
  EXPECT_THAT(none[0], HasSubstr("category s holds 0 tokens"));
  EXPECT_THAT(CategoryViolations(net, Marking({1, 0})), ElementsAre(HasSubstr("2 entries")));
  EXPECT_THAT(CategoryViolations(net, Marking({1, 0, -1})),
              ElementsAre(HasSubstr("P10 holds -1 tokens")));
}

TEST(Marking, CheckCategoriesThrowsWithContext) {
  const PetriNet net = ThreePlaces();
  EXPECT_NO_THROW(CheckCategories(net, Marking({0, 1, 0}), "ctx"));
  try {
    CheckCategories(net, Marking({0, 0, 0}), "after firing t9");
    FAIL() << "no error";
  } catch (const PetriNetError& e) {
    EXPECT_THAT(e.what(), HasSubstr("after firing t9: marking {} breaks the category invariant"));
  }
}

}  // namespace
}  // namespace dsloc
