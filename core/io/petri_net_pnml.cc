// PNML export of a Petri net with a marking: ISO/IEC 15909-2 place/transition net (ptnet).
// Source: ISO/IEC 15909-2:2011; PNML 2009 grammar; pugixml 1.13 DOM API.
#include "core/io/petri_net_pnml.h"

#include <pugixml.hpp>
#include <sstream>

#include "core/petri/petri_error.h"

namespace dsloc {
namespace {

constexpr const char* kPnmlNs = "http://www.pnml.org/version-2009/grammar/pnml";
constexpr const char* kPtnetType = "http://www.pnml.org/version-2009/grammar/ptnet";

void AddText(pugi::xml_node parent, const char* element, const std::string& text) {
  parent.append_child(element).append_child("text").text().set(text.c_str());
}

pugi::xml_node ToolSpecific(pugi::xml_node parent) {
  pugi::xml_node t = parent.append_child("toolspecific");
  t.append_attribute("tool") = "dsloc";
  t.append_attribute("version") = "1";
  return t;
}

void AddArc(pugi::xml_node page, const std::string& id, const std::string& source,
            const std::string& target, int weight) {
  pugi::xml_node arc = page.append_child("arc");
  arc.append_attribute("id") = id.c_str();
  arc.append_attribute("source") = source.c_str();
  arc.append_attribute("target") = target.c_str();
  if (weight != 1) AddText(arc, "inscription", std::to_string(weight));
}

}  // namespace

std::string ToPnml(const PetriNet& net, const Marking& marking) {
  if (marking.size() != net.places().size()) {
    throw PetriNetError("ToPnml: marking does not fit net " + net.name());
  }
  pugi::xml_document doc;
  pugi::xml_node decl = doc.append_child(pugi::node_declaration);
  decl.append_attribute("version") = "1.0";
  decl.append_attribute("encoding") = "UTF-8";
  pugi::xml_node pnml = doc.append_child("pnml");
  pnml.append_attribute("xmlns") = kPnmlNs;
  pugi::xml_node xnet = pnml.append_child("net");
  xnet.append_attribute("id") = net.name().c_str();
  xnet.append_attribute("type") = kPtnetType;
  AddText(xnet, "name", net.name());
  pugi::xml_node page = xnet.append_child("page");
  page.append_attribute("id") = (net.name() + "_page").c_str();

  for (std::size_t p = 0; p < net.places().size(); ++p) {
    const Place& place = net.places()[p];
    pugi::xml_node x = page.append_child("place");
    x.append_attribute("id") = place.id.c_str();
    AddText(x, "name", place.label.empty() ? place.id : place.id + " " + place.label);
    const int tokens = marking[static_cast<int>(p)];
    if (tokens > 0) AddText(x, "initialMarking", std::to_string(tokens));
    const int c = net.CategoryOf(static_cast<int>(p));
    if (c >= 0) {
      ToolSpecific(x).append_child("category").text().set(net.categories()[c].id.c_str());
    }
  }
  for (const Transition& t : net.transitions()) {
    pugi::xml_node x = page.append_child("transition");
    x.append_attribute("id") = t.id.c_str();
    AddText(x, "name", t.id);
    if (!t.paper.empty() || !t.event.empty()) {
      pugi::xml_node tool = ToolSpecific(x);
      if (!t.paper.empty()) tool.append_child("paper").text().set(t.paper.c_str());
      if (!t.event.empty()) tool.append_child("event").text().set(t.event.c_str());
    }
  }
  for (const Transition& t : net.transitions()) {
    for (const Arc& a : t.inputs) {
      const std::string& p = net.places()[a.place].id;
      AddArc(page, t.id + "_in_" + p, p, t.id, a.weight);
    }
    for (const Arc& a : t.outputs) {
      const std::string& p = net.places()[a.place].id;
      AddArc(page, t.id + "_out_" + p, t.id, p, a.weight);
    }
    for (const Arc& a : t.reads) {
      const std::string& p = net.places()[a.place].id;
      AddArc(page, t.id + "_read_" + p, p, t.id, a.weight);
      AddArc(page, t.id + "_readback_" + p, t.id, p, a.weight);
    }
  }
  if (!net.categories().empty()) {
    pugi::xml_node tool = ToolSpecific(xnet);
    for (const Category& c : net.categories()) {
      pugi::xml_node x = tool.append_child("category");
      x.append_attribute("id") = c.id.c_str();
      x.append_attribute("label") = c.label.c_str();
    }
  }
  std::ostringstream out;
  doc.save(out, "  ", pugi::format_default, pugi::encoding_utf8);
  return out.str();
}

}  // namespace dsloc
