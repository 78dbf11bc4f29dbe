// A marking of a place/transition net and the one-token-per-category check.
// Source: Murata (1989) §II; Lee & Chung (2006) §III-A.
#include "core/petri/marking.h"

#include "core/petri/petri_error.h"

namespace dsloc {

Marking Marking::OfPlaces(const PetriNet& net, const std::vector<std::string>& place_ids) {
  std::vector<int> tokens(net.places().size(), 0);
  for (const std::string& id : place_ids) ++tokens[net.PlaceAt(id)];
  return Marking(std::move(tokens));
}

std::vector<std::string> Marking::MarkedPlaces(const PetriNet& net) const {
  std::vector<std::string> out;
  for (std::size_t p = 0; p < tokens_.size() && p < net.places().size(); ++p) {
    if (tokens_[p] > 0) out.push_back(net.places()[p].id);
  }
  return out;
}

std::string Marking::ToString(const PetriNet& net) const {
  std::string s = "{";
  bool first = true;
  for (std::size_t p = 0; p < tokens_.size() && p < net.places().size(); ++p) {
    if (tokens_[p] <= 0) continue;
    if (!first) s += ',';
    s += net.places()[p].id;
    if (tokens_[p] > 1) s.append("*").append(std::to_string(tokens_[p]));
    first = false;
  }
  return s + "}";
}

std::vector<std::string> CategoryViolations(const PetriNet& net, const Marking& m) {
  std::vector<std::string> out;
  if (m.size() != net.places().size()) {
    out.push_back("marking has " + std::to_string(m.size()) + " entries, net " + net.name() +
                  " has " + std::to_string(net.places().size()) + " places");
    return out;
  }
  for (std::size_t p = 0; p < m.size(); ++p) {
    if (m[static_cast<int>(p)] < 0) {
      out.push_back("place " + net.places()[p].id + " holds " + std::to_string(m[p]) + " tokens");
    }
  }
  for (const Category& c : net.categories()) {
    int total = 0;
    std::string where;
    for (int p : c.places) {
      total += m[p];
      if (m[p] != 0) {
        where += (where.empty() ? "" : ", ") + net.places()[p].id + "=" + std::to_string(m[p]);
      }
    }
    if (total != 1) {
      out.push_back("category " + c.id + " holds " + std::to_string(total) +
                    " tokens, expected exactly 1" + (where.empty() ? "" : " (" + where + ")"));
    }
  }
  return out;
}

void CheckCategories(const PetriNet& net, const Marking& m, const std::string& context) {
  const auto v = CategoryViolations(net, m);
  if (v.empty()) return;
  std::string msg = context + ": marking " + m.ToString(net) + " breaks the category invariant:";
  for (const auto& s : v) msg += "\n  " + s;
  throw PetriNetError(msg);
}

}  // namespace dsloc
