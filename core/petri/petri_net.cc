// A plain place/transition net: places, categories, transitions with weighted and read arcs.
// Source: Murata (1989) definitions; validation rules are dsloc's.
#include "core/petri/petri_net.h"

#include <map>
#include <set>

#include "core/petri/petri_error.h"

namespace dsloc {
namespace {

void CheckArcs(const std::vector<Arc>& arcs, const std::string& side, const Transition& t,
               const std::vector<Place>& places) {
  std::set<int> seen;
  for (const Arc& a : arcs) {
    if (a.place < 0 || a.place >= static_cast<int>(places.size())) {
      throw PetriNetError("transition " + t.id + ": " + side + " arc to unknown place index " +
                          std::to_string(a.place));
    }
    if (a.weight <= 0) {
      throw PetriNetError("transition " + t.id + ": " + side + " arc " + places[a.place].id +
                          " has weight " + std::to_string(a.weight) + ", expected > 0");
    }
    if (!seen.insert(a.place).second) {
      throw PetriNetError("transition " + t.id + ": place " + places[a.place].id +
                          " appears twice among the " + side + " arcs");
    }
  }
}

std::optional<int> Find(const auto& items, std::string_view id) {
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (items[i].id == id) return static_cast<int>(i);
  }
  return std::nullopt;
}

}  // namespace

PetriNet::PetriNet(std::string name, std::vector<Place> places, std::vector<Category> categories,
                   std::vector<Transition> transitions)
    : name_(std::move(name)),
      places_(std::move(places)),
      categories_(std::move(categories)),
      transitions_(std::move(transitions)),
      category_of_(places_.size(), -1) {
  std::set<std::string> ids;  // places and transitions share one id space (as in PNML)
  const auto claim = [&ids](const std::string& id, const std::string& what) {
    if (id.empty()) throw PetriNetError(what + " with an empty id");
    if (!ids.insert(id).second) throw PetriNetError("duplicate id '" + id + "' (" + what + ")");
  };
  for (const Place& p : places_) claim(p.id, "place");
  for (const Transition& t : transitions_) claim(t.id, "transition");

  std::set<std::string> category_ids;
  for (std::size_t c = 0; c < categories_.size(); ++c) {
    const Category& cat = categories_[c];
    if (cat.id.empty()) throw PetriNetError("category with an empty id");
    if (!category_ids.insert(cat.id).second) {
      throw PetriNetError("duplicate category id '" + cat.id + "'");
    }
    if (cat.places.empty()) throw PetriNetError("category " + cat.id + " has no places");
    for (int p : cat.places) {
      if (p < 0 || p >= static_cast<int>(places_.size())) {
        throw PetriNetError("category " + cat.id + ": unknown place index " + std::to_string(p));
      }
      if (category_of_[p] != -1) {
        throw PetriNetError("place " + places_[p].id + " is in categories " +
                            categories_[category_of_[p]].id + " and " + cat.id);
      }
      category_of_[p] = static_cast<int>(c);
    }
  }

  for (const Transition& t : transitions_) {
    CheckArcs(t.inputs, "input", t, places_);
    CheckArcs(t.outputs, "output", t, places_);
    CheckArcs(t.reads, "read", t, places_);
    for (const Arc& r : t.reads) {
      for (const auto* side : {&t.inputs, &t.outputs}) {
        for (const Arc& a : *side) {
          if (a.place == r.place) {
            throw PetriNetError("transition " + t.id + ": place " + places_[r.place].id +
                                " is both read and consumed/produced");
          }
        }
      }
    }
  }
}

std::optional<int> PetriNet::PlaceIndex(std::string_view id) const { return Find(places_, id); }
std::optional<int> PetriNet::TransitionIndex(std::string_view id) const {
  return Find(transitions_, id);
}
std::optional<int> PetriNet::CategoryIndex(std::string_view id) const {
  return Find(categories_, id);
}

int PetriNet::PlaceAt(std::string_view id) const {
  const auto i = PlaceIndex(id);
  if (!i) throw PetriNetError("net " + name_ + " has no place '" + std::string(id) + "'");
  return *i;
}

int PetriNet::TransitionAt(std::string_view id) const {
  const auto i = TransitionIndex(id);
  if (!i) throw PetriNetError("net " + name_ + " has no transition '" + std::string(id) + "'");
  return *i;
}

std::vector<std::string> PetriNet::UnbalancedTransitions() const {
  std::vector<std::string> out;
  for (const Transition& t : transitions_) {
    std::map<int, int> flow;  // category -> tokens produced minus consumed
    for (const Arc& a : t.inputs) {
      if (category_of_[a.place] >= 0) flow[category_of_[a.place]] -= a.weight;
    }
    for (const Arc& a : t.outputs) {
      if (category_of_[a.place] >= 0) flow[category_of_[a.place]] += a.weight;
    }
    for (const auto& [c, delta] : flow) {
      if (delta != 0) {
        out.push_back("transition " + t.id + " changes the token count of category " +
                      categories_[c].id + " by " + std::to_string(delta));
      }
    }
  }
  return out;
}

}  // namespace dsloc
