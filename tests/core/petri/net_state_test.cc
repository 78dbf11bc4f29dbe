// NetState: a bad initial marking refused, events and settling logged in order, livelock reported.
// Source: core/petri/net_state.h.
#include "core/petri/net_state.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/petri/petri_error.h"

namespace dsloc {
namespace {

using ::testing::HasSubstr;

// Situation set {S0, S1} switched by events on/off; action set {A0, A1} follows S1 via read arcs.
PetriNet Follower() {
  std::vector<Transition> ts(4);
  ts[0] = {"on", "", "on", "", {{0, 1}}, {{1, 1}}, {}};
  ts[1] = {"off", "", "off", "", {{1, 1}}, {{0, 1}}, {}};
  ts[2] = {"act", "", "", "", {{2, 1}}, {{3, 1}}, {{1, 1}}};
  ts[3] = {"rest", "", "", "", {{3, 1}}, {{2, 1}}, {{0, 1}}};
  return PetriNet("f", {{"S0", ""}, {"S1", ""}, {"A0", ""}, {"A1", ""}},
                  {{"sit", "", {0, 1}}, {"act", "", {2, 3}}}, std::move(ts));
}

TEST(NetState, RejectsAnInitialMarkingBreakingTheInvariant) {
  EXPECT_THAT(
      [] {
        NetState(Follower(), Marking({1, 1, 1, 0}));
      },
      ::testing::ThrowsMessage<PetriNetError>(HasSubstr("category sit holds 2 tokens")));
}

TEST(NetState, EventsAndSettleAreLoggedInOrder) {
  NetState s(Follower(), Marking({1, 0, 1, 0}));
  EXPECT_TRUE(s.HandleEvent("on"));
  EXPECT_FALSE(s.HandleEvent("on"));  // already S1: nothing fires, nothing logged
  EXPECT_EQ(s.Settle(), 1);
  EXPECT_TRUE(s.Has("A1"));
  EXPECT_EQ(s.Settle(), 0);
  ASSERT_EQ(s.log().size(), 2u);
  EXPECT_EQ(s.log()[0].sequence, 0u);
  EXPECT_EQ(s.log()[0].cause, "on");
  EXPECT_EQ(s.log()[0].after, Marking({0, 1, 1, 0}));
  EXPECT_EQ(s.log()[1].cause, "quiescence");
  EXPECT_EQ(s.net().transitions()[s.log()[1].transition].id, "act");
  s.ClearLog();
  s.Fire("off");
  EXPECT_EQ(s.log().at(0).sequence, 2u);
  EXPECT_EQ(s.log().at(0).cause, "direct");
  EXPECT_THROW(s.Fire("off"), PetriNetError);
  EXPECT_THROW(s.HandleEvent("sideways"), PetriNetError);
}

TEST(NetState, SettleThrowsOnLivelockAndKeepsTheMarking) {
  std::vector<Transition> ts(2);
  ts[0] = {"ab", "", "", "", {{0, 1}}, {{1, 1}}, {}};
  ts[1] = {"ba", "", "", "", {{1, 1}}, {{0, 1}}, {}};
  NetState s(PetriNet("l", {{"A", ""}, {"B", ""}}, {}, std::move(ts)), Marking({1, 0}));
  EXPECT_THAT([&] { s.Settle(50); },
              ::testing::ThrowsMessage<PetriNetError>(
                  HasSubstr("no quiescence after 50 firings from {A} (livelock among ab, ba)")));
  EXPECT_EQ(s.marking(), Marking({1, 0}));
  EXPECT_TRUE(s.log().empty());
}

}  // namespace
}  // namespace dsloc
