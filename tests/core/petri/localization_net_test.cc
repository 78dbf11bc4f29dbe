// The localization net (core/petri/README.md): the paper's marking sequences and an exhaustive
// check of the action rules over every situation and every starting action marking.
#include "core/petri/localization_net.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "core/io/petri_net_yaml.h"
#include "core/petri/net_state.h"

namespace dsloc {
namespace {

using ::testing::ElementsAreArray;

NetState FromPlaces(const std::vector<std::string>& places) {
  LoadedPetriNet loaded = LoadLocalizationNet();
  const Marking m = Marking::OfPlaces(loaded.net, places);
  return NetState(std::move(loaded.net), m);
}

// Reports the situation events, then fires the action transitions to quiescence.
std::vector<std::string> Update(NetState& s, const std::vector<std::string_view>& events) {
  for (const auto e : events) s.HandleEvent(e);
  s.Settle();
  return s.marking().MarkedPlaces(s.net());
}

TEST(LocalizationNet, EmbeddedTextMatchesTheShippedFile) {
  std::ifstream in(std::string(DSLOC_SOURCE_DIR) + "/core/petri/localization_net.yaml");
  ASSERT_TRUE(in);
  std::ostringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), LocalizationNetYamlText());
}

TEST(LocalizationNet, InitialMarkingIsFig6a) {
  const LoadedPetriNet n = LoadLocalizationNet();
  EXPECT_EQ(n.initial.ToString(n.net), "{P2,P3,P6,P8,P10,P13,P17}");
  EXPECT_EQ(n.net.places().size(), 17u);
  EXPECT_EQ(n.net.categories().size(), 7u);
  // Every paper transition t1..t17 is implemented by at least one net transition.
  for (int k = 1; k <= 17; ++k) {
    int count = 0;
    for (const Transition& t : n.net.transitions()) count += t.paper == "t" + std::to_string(k);
    EXPECT_GE(count, 1) << "t" << k;
  }
  // The initial marking is already quiescent.
  NetState s(n.net, n.initial);
  EXPECT_EQ(s.Settle(), 0);
}

TEST(LocalizationNet, Fig6GlobalToLocal) {
  NetState s = FromPlaces({"P2", "P3", "P6", "P8", "P10", "P13", "P17"});
  // 6(b): reliability 89 % (Rel), v(s) 40.7 m^2 still global (Glo: nothing to do).
  EXPECT_THAT(
      Update(s, {net_event::kNpoly, net_event::kStatic, net_event::kGlobal, net_event::kReliable}),
      ElementsAreArray({"P2", "P3", "P6", "P7", "P10", "P13", "P17"}));
  // 6(c): v(s) 29.99 m^2 (Loc), reliability 74 % (Rel).
  EXPECT_THAT(
      Update(s, {net_event::kNpoly, net_event::kStatic, net_event::kLocal, net_event::kReliable}),
      ElementsAreArray({"P2", "P3", "P5", "P7", "P10", "P12", "P16"}));
  // 6(d): same events, same marking.
  EXPECT_THAT(Update(s, {net_event::kLocal, net_event::kReliable}),
              ElementsAreArray({"P2", "P3", "P5", "P7", "P10", "P12", "P16"}));
}

TEST(LocalizationNet, Fig8CrowdSkipsTheUpdateAndRecovers) {
  NetState s = FromPlaces({"P2", "P3", "P5", "P7", "P10", "P12", "P16"});
  // 8(b): 49.8 % corruption is still static, reliable: nothing changes.
  EXPECT_THAT(Update(s, {net_event::kStatic, net_event::kReliable}),
              ElementsAreArray({"P2", "P3", "P5", "P7", "P10", "P12", "P16"}));
  // 8(c): 55 % corruption (DE), reliability 21.1 % (Nrel).
  EXPECT_THAT(Update(s, {net_event::kDynamic, net_event::kNotReliable}),
              ElementsAreArray({"P2", "P4", "P5", "P8", "P11", "P12", "P15"}));
  // 8(d): 1.3 % corruption (SE), reliability 97.8 % (Rel).
  EXPECT_THAT(Update(s, {net_event::kStatic, net_event::kReliable}),
              ElementsAreArray({"P2", "P3", "P5", "P7", "P10", "P12", "P16"}));
}

TEST(LocalizationNet, DynamicAloneSkipsTheUpdateAndFallsBackToOdometry) {
  NetState s = FromPlaces({"P2", "P3", "P5", "P7", "P10", "P12", "P16"});
  // Reliable but dynamic: "not P11" fails, so t16 cannot hold P16; t15 takes over (P11).
  EXPECT_THAT(Update(s, {net_event::kDynamic}),
              ElementsAreArray({"P2", "P4", "P5", "P7", "P11", "P12", "P15"}));
}

TEST(LocalizationNet, PolygonalAndStaticSelectRisfPlusAsf) {
  NetState s = FromPlaces({"P2", "P3", "P6", "P8", "P10", "P13", "P17"});
  EXPECT_THAT(Update(s, {net_event::kPoly}),
              ElementsAreArray({"P1", "P3", "P6", "P8", "P9", "P13", "P17"}));
  EXPECT_THAT(Update(s, {net_event::kLocal, net_event::kReliable}),
              ElementsAreArray({"P1", "P3", "P5", "P7", "P9", "P12", "P16"}));
  EXPECT_THAT(Update(s, {net_event::kDynamic}),
              ElementsAreArray({"P1", "P4", "P5", "P7", "P11", "P12", "P15"}));
  EXPECT_THAT(Update(s, {net_event::kStatic, net_event::kNpoly}),
              ElementsAreArray({"P2", "P3", "P5", "P7", "P10", "P12", "P16"}));
}

TEST(LocalizationNet, SpreadSamplesMakeThePositionUnknown) {
  NetState s = FromPlaces({"P2", "P3", "P5", "P7", "P10", "P12", "P16"});
  EXPECT_THAT(Update(s, {net_event::kGlobal, net_event::kNotReliable}),
              ElementsAreArray({"P2", "P3", "P6", "P8", "P10", "P13", "P17"}));
  // Converged but unreliable: still unknown, still exploring (no t15 from P17).
  EXPECT_THAT(Update(s, {net_event::kLocal}),
              ElementsAreArray({"P2", "P3", "P5", "P8", "P10", "P13", "P17"}));
}

TEST(LocalizationNet, InitialPoseIsKnownUntilTheLocalizerConfirmsIt) {
  NetState s = FromPlaces({"P2", "P3", "P5", "P8", "P10", "P13", "P17"});
  EXPECT_TRUE(s.HandleEvent(net_event::kInitialPose));
  EXPECT_TRUE(s.Has("P14"));
  EXPECT_FALSE(s.HandleEvent(net_event::kInitialPose));  // already P14
  // P14 with P5 but not reliable: dead reckoning from the given pose (t15), path tracking (t12).
  EXPECT_THAT(Update(s, {}), ElementsAreArray({"P2", "P3", "P5", "P8", "P10", "P12", "P15"}));
  NetState r = FromPlaces({"P2", "P3", "P5", "P7", "P10", "P12", "P14"});
  EXPECT_EQ(r.Settle(), 1);  // t16 from P14
  EXPECT_TRUE(r.Has("P16"));
}

// Exhaustive: every situation (sets 1-4) from every starting action marking (sets 5-7) settles
// within a few firings to the marking the action rules of core/petri/README.md prescribe.
TEST(LocalizationNet, ActionRulesHoldForEverySituationAndStart) {
  const LoadedPetriNet n = LoadLocalizationNet();
  int cases = 0;
  for (const char* s1 : {"P1", "P2"}) {
    for (const char* s2 : {"P3", "P4"}) {
      for (const char* s3 : {"P5", "P6"}) {
        for (const char* s4 : {"P7", "P8"}) {
          for (const char* s5 : {"P9", "P10", "P11"}) {
            for (const char* s6 : {"P12", "P13"}) {
              for (const char* s7 : {"P14", "P15", "P16", "P17"}) {
                const std::string a = s1, b = s2, c = s3, d = s4, start7 = s7;
                NetState s(n.net, Marking::OfPlaces(n.net, {a, b, c, d, s5, s6, s7}));
                ASSERT_LE(s.Settle(10), 3);
                const std::string want5 = b == "P4" ? "P11" : (a == "P1" ? "P9" : "P10");
                std::string want7 = start7;
                if (c == "P6") {
                  want7 = "P17";
                } else if (d == "P7" && want5 != "P11") {
                  want7 = "P16";
                } else if (start7 == "P14" || start7 == "P16") {
                  want7 = "P15";
                }
                const std::string want6 = (c == "P5" && want7 != "P17") ? "P12" : "P13";
                EXPECT_THAT(s.marking().MarkedPlaces(n.net),
                            ElementsAreArray({a, b, c, d, want5, want6, want7}))
                    << "from "
                    << Marking::OfPlaces(n.net, {a, b, c, d, s5, s6, s7}).ToString(n.net);
                ++cases;
              }
            }
          }
        }
      }
    }
  }
  EXPECT_EQ(cases, 2 * 2 * 2 * 2 * 3 * 2 * 4);
}

}  // namespace
}  // namespace dsloc
