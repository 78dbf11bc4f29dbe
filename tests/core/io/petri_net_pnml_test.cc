// PNML export: a well-formed ptnet with its marking and arcs, weights as inscriptions, escaping.
// Source: core/io/petri_net_pnml.h.
#include "core/io/petri_net_pnml.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>
#include <pugixml.hpp>
#include <set>

#include "core/io/petri_net_yaml.h"

namespace dsloc {
namespace {

using ::testing::HasSubstr;

pugi::xml_document Parse(const std::string& xml) {
  pugi::xml_document doc;
  const pugi::xml_parse_result r = doc.load_string(xml.c_str());
  EXPECT_TRUE(r) << r.description() << " at offset " << r.offset;
  return doc;
}

TEST(PetriNetPnml, LocalizationNetIsWellFormedPtnetWithTheCurrentMarking) {
  const LoadedPetriNet n = LoadLocalizationNet();
  const Marking m = Marking::OfPlaces(n.net, {"P2", "P4", "P5", "P8", "P11", "P12", "P15"});
  const std::string xml = ToPnml(n.net, m);
  const pugi::xml_document doc = Parse(xml);
  const pugi::xml_node pnml = doc.child("pnml");
  EXPECT_STREQ(pnml.attribute("xmlns").value(), "http://www.pnml.org/version-2009/grammar/pnml");
  const pugi::xml_node net = pnml.child("net");
  EXPECT_STREQ(net.attribute("type").value(), "http://www.pnml.org/version-2009/grammar/ptnet");
  EXPECT_STREQ(net.child("name").child_value("text"), "dsloc_localization");
  const pugi::xml_node page = net.child("page");

  std::set<std::string> ids;
  std::set<std::string> marked;
  int places = 0;
  for (pugi::xml_node p : page.children("place")) {
    ++places;
    EXPECT_TRUE(ids.insert(p.attribute("id").value()).second);
    if (p.child("initialMarking")) {
      EXPECT_STREQ(p.child("initialMarking").child_value("text"), "1");
      marked.insert(p.attribute("id").value());
    }
  }
  EXPECT_EQ(places, 17);
  EXPECT_EQ(marked, (std::set<std::string>{"P11", "P12", "P15", "P2", "P4", "P5", "P8"}));
  int transitions = 0;
  for (pugi::xml_node t : page.children("transition")) {
    ++transitions;
    EXPECT_TRUE(ids.insert(t.attribute("id").value()).second);
  }
  EXPECT_EQ(transitions, static_cast<int>(n.net.transitions().size()));
  // Every arc joins a place and a transition that exist; a read arc is a self-loop pair.
  std::map<std::pair<std::string, std::string>, int> arcs;
  for (pugi::xml_node a : page.children("arc")) {
    EXPECT_TRUE(ids.insert(a.attribute("id").value()).second) << a.attribute("id").value();
    const std::string s = a.attribute("source").value(), t = a.attribute("target").value();
    EXPECT_TRUE(ids.count(s) && ids.count(t)) << s << " -> " << t;
    EXPECT_NE(s.front(), t.front()) << "arcs join a place and a transition";
    ++arcs[{s, t}];
  }
  EXPECT_EQ(arcs.count({"P1", "t9_from_P10"}), 1u);
  EXPECT_EQ(arcs.count({"t9_from_P10", "P1"}), 1u);
  EXPECT_EQ(arcs.count({"P10", "t9_from_P10"}), 1u);
  EXPECT_EQ(arcs.count({"t9_from_P10", "P9"}), 1u);
  EXPECT_EQ(arcs.count({"t9_from_P10", "P10"}), 0u);
}

TEST(PetriNetPnml, WeightsBecomeInscriptionsAndTextIsEscaped) {
  std::vector<Transition> ts(1);
  ts[0] = {"t<&>", "", "", "", {{0, 2}}, {{1, 3}}, {}};
  const PetriNet net("n&\"x\"", {{"A", "<a>"}, {"B", ""}}, {}, std::move(ts));
  const std::string xml = ToPnml(net, Marking({5, 0}));
  const pugi::xml_document doc = Parse(xml);
  const pugi::xml_node page = doc.child("pnml").child("net").child("page");
  EXPECT_STREQ(page.find_child_by_attribute("place", "id", "A").child("name").child_value("text"),
               "A <a>");
  EXPECT_STREQ(
      page.find_child_by_attribute("place", "id", "A").child("initialMarking").child_value("text"),
      "5");
  EXPECT_FALSE(page.find_child_by_attribute("place", "id", "B").child("initialMarking"));
  std::vector<std::string> weights;
  for (pugi::xml_node a : page.children("arc")) {
    weights.push_back(a.child("inscription").child_value("text"));
  }
  EXPECT_EQ(weights, (std::vector<std::string>{"2", "3"}));
  EXPECT_EQ(ToPnml(net, Marking({5, 0})), xml);  // deterministic
  EXPECT_THAT(xml, HasSubstr("<?xml version=\"1.0\" encoding=\"UTF-8\"?>"));
}

}  // namespace
}  // namespace dsloc
