// Graphviz DOT drawing of a Petri net with its current marking.
// Source: Graphviz DOT language reference.
#include "core/io/petri_net_dot.h"

#include <algorithm>
#include <vector>

#include "core/petri/firing.h"
#include "core/petri/petri_error.h"

namespace dsloc {
namespace {

// A double-quoted DOT string; `\n` sequences already in `s` are kept as line breaks.
std::string Quote(const std::string& s) {
  std::string q = "\"";
  for (char c : s) {
    if (c == '"')
      q += "\\\"";
    else if (c == '\n')
      q += "\\n";
    else
      q += c;
  }
  return q + "\"";
}

std::string Tokens(int n) {
  if (n <= 0) return "";
  if (n > 3) return "●×" + std::to_string(n);
  std::string s;
  for (int i = 0; i < n; ++i) s += "●";
  return s;
}

std::string PlaceNode(const Place& p, int tokens, const std::string& indent) {
  std::string label = p.id;
  label.append("\n").append(tokens > 0 ? Tokens(tokens) : " ");
  std::string s =
      indent + Quote(p.id) + " [shape=circle, width=0.6, fixedsize=true, label=" + Quote(label);
  if (!p.label.empty()) s += ", xlabel=" + Quote(p.label);
  if (tokens > 0) s += ", style=filled, fillcolor=\"#ffe08a\", penwidth=2";
  return s + "];\n";
}

}  // namespace

std::string ToDot(const PetriNet& net, const Marking& marking) {
  if (marking.size() != net.places().size()) {
    throw PetriNetError("ToDot: marking does not fit net " + net.name());
  }
  std::string out = "digraph " + Quote(net.name()) + " {\n";
  out += "  rankdir=LR;\n  forcelabels=true;\n  node [fontname=\"Helvetica\", fontsize=10];\n";
  out += "  edge [fontname=\"Helvetica\", fontsize=9];\n";
  out += "  label=" + Quote(net.name() + " " + marking.ToString(net)) + ";\n";
  for (std::size_t c = 0; c < net.categories().size(); ++c) {
    const Category& cat = net.categories()[c];
    out += "  subgraph " + Quote("cluster_" + cat.id) + " {\n";
    out += "    label=" + Quote(cat.label.empty() ? cat.id : cat.id + ": " + cat.label) + ";\n";
    out += "    style=rounded;\n";
    for (int p : cat.places) out += PlaceNode(net.places()[p], marking[p], "    ");
    out += "  }\n";
  }
  for (std::size_t p = 0; p < net.places().size(); ++p) {
    if (net.CategoryOf(static_cast<int>(p)) < 0) {
      out += PlaceNode(net.places()[p], marking[static_cast<int>(p)], "  ");
    }
  }
  for (std::size_t t = 0; t < net.transitions().size(); ++t) {
    const Transition& tr = net.transitions()[t];
    const bool enabled = IsEnabled(net, marking, static_cast<int>(t));
    std::string label = tr.id;
    if (tr.external()) label += "\n[" + tr.event + "]";
    out += "  " + Quote(tr.id) + " [shape=box, height=0.2, label=" + Quote(label);
    out += enabled ? ", penwidth=2.5, color=\"#c03000\"" : ", color=\"#606060\"";
    out += "];\n";
  }
  std::vector<std::string> edges;
  const auto weight = [](int w) {
    return w == 1 ? std::string() : ", label=\"" + std::to_string(w) + "\"";
  };
  for (const Transition& tr : net.transitions()) {
    for (const Arc& a : tr.inputs) {
      edges.push_back("  " + Quote(net.places()[a.place].id) + " -> " + Quote(tr.id) + " [" +
                      "arrowhead=normal" + weight(a.weight) + "];\n");
    }
    for (const Arc& a : tr.outputs) {
      edges.push_back("  " + Quote(tr.id) + " -> " + Quote(net.places()[a.place].id) + " [" +
                      "arrowhead=normal" + weight(a.weight) + "];\n");
    }
    for (const Arc& a : tr.reads) {
      edges.push_back("  " + Quote(net.places()[a.place].id) + " -> " + Quote(tr.id) +
                      " [style=dashed, dir=both, arrowtail=normal, color=\"#808080\"" +
                      weight(a.weight) + "];\n");
    }
  }
  std::sort(edges.begin(), edges.end());
  for (const auto& e : edges) out += e;
  return out + "}\n";
}

}  // namespace dsloc
