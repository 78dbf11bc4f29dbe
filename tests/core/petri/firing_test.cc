// P/T net firing: weighted and read arcs, disabled-firing and invariant errors, events, quiescence.
// Source: core/petri/firing.h.
#include "core/petri/firing.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/petri/petri_error.h"

namespace dsloc {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

Transition T(std::string id, std::vector<Arc> in, std::vector<Arc> out, std::vector<Arc> read = {},
             std::string event = "") {
  Transition t;
  t.id = std::move(id);
  t.event = std::move(event);
  t.inputs = std::move(in);
  t.outputs = std::move(out);
  t.reads = std::move(read);
  return t;
}

// Places A=0, B=1, R=2 (no categories).
PetriNet Weighted() {
  return PetriNet("w", {{"A", ""}, {"B", ""}, {"R", ""}}, {},
                  {T("take2", {{0, 2}}, {{1, 3}}), T("if_r", {{0, 1}}, {{1, 1}}, {{2, 1}})});
}

TEST(Firing, WeightedInputNeedsEnoughTokensAndOutputAddsWeight) {
  const PetriNet net = Weighted();
  EXPECT_FALSE(IsEnabled(net, Marking({1, 0, 0}), 0));
  EXPECT_TRUE(IsEnabled(net, Marking({2, 0, 0}), 0));
  EXPECT_EQ(Fire(net, Marking({3, 1, 0}), 0), Marking({1, 4, 0}));
}

TEST(Firing, ReadArcTestsWithoutConsuming) {
  const PetriNet net = Weighted();
  EXPECT_FALSE(IsEnabled(net, Marking({1, 0, 0}), 1));
  EXPECT_TRUE(IsEnabled(net, Marking({1, 0, 1}), 1));
  EXPECT_EQ(Fire(net, Marking({1, 0, 1}), 1), Marking({0, 1, 1}));
  EXPECT_THAT(EnabledTransitions(net, Marking({2, 0, 1})), ElementsAre(0, 1));
}

TEST(Firing, FiringADisabledTransitionIsAnError) {
  const PetriNet net = Weighted();
  try {
    Fire(net, Marking({1, 0, 0}), 0);
    FAIL() << "no error";
  } catch (const PetriNetError& e) {
    EXPECT_THAT(e.what(), HasSubstr("transition take2 is not enabled in marking {A}"));
  }
  EXPECT_THROW(IsEnabled(net, Marking({1, 0}), 0), PetriNetError);
}

TEST(Firing, InvariantViolationIsReportedAfterFiring) {
  // Category {A, B}; "leak" consumes A and produces nothing, "double" produces two tokens.
  const PetriNet net(
      "c", {{"A", ""}, {"B", ""}}, {{"set", "", {0, 1}}},
      {T("move", {{0, 1}}, {{1, 1}}), T("leak", {{0, 1}}, {}), T("double", {{0, 1}}, {{1, 2}})});
  EXPECT_EQ(Fire(net, Marking({1, 0}), 0), Marking({0, 1}));
  try {
    Fire(net, Marking({1, 0}), 1);
    FAIL() << "no error";
  } catch (const PetriNetError& e) {
    EXPECT_THAT(e.what(), HasSubstr("after firing leak in {A}: marking {}"));
    EXPECT_THAT(e.what(), HasSubstr("category set holds 0 tokens"));
  }
  EXPECT_THAT(
      [&] {
        Fire(net, Marking({1, 0}), 2);
      },
      ::testing::ThrowsMessage<PetriNetError>(HasSubstr("set holds 2 tokens")));
}

TEST(Firing, EventFiresFirstEnabledTransitionOfThatEvent) {
  // Event "go" moves the token to C from A or from B; "back" moves C to A.
  const PetriNet net(
      "e", {{"A", ""}, {"B", ""}, {"C", ""}}, {{"s", "", {0, 1, 2}}},
      {T("go_from_A", {{0, 1}}, {{2, 1}}, {}, "go"), T("go_from_B", {{1, 1}}, {{2, 1}}, {}, "go"),
       T("back", {{2, 1}}, {{0, 1}}, {}, "back")});
  const EventOutcome from_b = FireEvent(net, Marking({0, 1, 0}), "go");
  EXPECT_EQ(from_b.fired, 1);
  EXPECT_EQ(from_b.marking, Marking({0, 0, 1}));
  const EventOutcome already = FireEvent(net, Marking({0, 0, 1}), "go");
  EXPECT_EQ(already.fired, std::nullopt);
  EXPECT_EQ(already.marking, Marking({0, 0, 1}));
  EXPECT_THAT(
      [&] {
        FireEvent(net, Marking({1, 0, 0}), "jump");
      },
      ::testing::ThrowsMessage<PetriNetError>(HasSubstr("no transition for event 'jump'")));
}

TEST(Firing, QuiescenceFiresInternalTransitionsInDeclaredOrderOnly) {
  // A -> B -> C internally; "ext" (C -> A) is external and must not fire; "alt" competes with
  // "ab" for A but is declared later, so it never wins.
  const PetriNet net("q", {{"A", ""}, {"B", ""}, {"C", ""}, {"D", ""}}, {},
                     {T("bc", {{1, 1}}, {{2, 1}}), T("ab", {{0, 1}}, {{1, 1}}),
                      T("alt", {{0, 1}}, {{3, 1}}), T("ext", {{2, 1}}, {{0, 1}}, {}, "e")});
  const QuiescenceOutcome r = FireToQuiescence(net, Marking({1, 0, 0, 0}), 10);
  EXPECT_TRUE(r.quiescent);
  EXPECT_THAT(r.fired, ElementsAre(1, 0));  // ab, then the scan restarts and finds bc
  EXPECT_EQ(r.marking, Marking({0, 0, 1, 0}));
  const QuiescenceOutcome none = FireToQuiescence(net, Marking({0, 0, 1, 0}), 10);
  EXPECT_TRUE(none.quiescent);
  EXPECT_TRUE(none.fired.empty());
}

TEST(Firing, QuiescenceBoundReportsLivelock) {
  const PetriNet net("l", {{"A", ""}, {"B", ""}}, {{"s", "", {0, 1}}},
                     {T("ab", {{0, 1}}, {{1, 1}}), T("ba", {{1, 1}}, {{0, 1}})});
  const QuiescenceOutcome r = FireToQuiescence(net, Marking({1, 0}), 7);
  EXPECT_FALSE(r.quiescent);
  EXPECT_EQ(r.fired.size(), 7u);
  EXPECT_EQ(r.marking, Marking({0, 1}));  // seven alternating firings from A end in B
  // Exactly reaching quiescence at the bound is not a livelock.
  const PetriNet once("o", {{"A", ""}, {"B", ""}}, {}, {T("ab", {{0, 1}}, {{1, 1}})});
  EXPECT_TRUE(FireToQuiescence(once, Marking({1, 0}), 1).quiescent);
  EXPECT_FALSE(FireToQuiescence(once, Marking({2, 0}), 1).quiescent);
}

}  // namespace
}  // namespace dsloc
