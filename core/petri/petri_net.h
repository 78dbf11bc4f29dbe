// A plain place/transition net: places, categories, transitions with weighted and read arcs.
// Source: Murata, "Petri nets: properties, analysis and applications" (1989); Lee & Chung (2006)
// III.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dsloc {

struct Place {
  std::string id;     // unique among places and transitions, e.g. "P16"
  std::string label;  // human text, e.g. "position from localizer"
};

// A set of places holding exactly one token in every reachable marking (a P-invariant).
struct Category {
  std::string id;           // e.g. "set7"
  std::string label;        // e.g. "robot position"
  std::vector<int> places;  // indices into PetriNet::places(), declaration order
};

struct Arc {
  int place = 0;
  int weight = 1;  // > 0
  bool operator==(const Arc&) const = default;
};

// A transition. Input arcs consume, output arcs produce, read arcs only test (a read arc of weight
// w is the self-loop pair place->t, t->place with weight w, so the net stays a plain P/T net).
// A transition with a non-empty `event` is external: it fires only when that event is reported
// (see FireEvent); all others are internal and fire in FireToQuiescence.
struct Transition {
  std::string id;     // unique, e.g. "t16_from_P15_P10"
  std::string paper;  // the paper's transition this one implements, e.g. "t16" (may be empty)
  std::string event;  // external event name, e.g. "Poly"; empty for internal transitions
  std::string label;  // human text
  std::vector<Arc> inputs;
  std::vector<Arc> outputs;
  std::vector<Arc> reads;
  bool external() const { return !event.empty(); }
};

// An immutable, validated net. Transition order is the declared order, which is also the order in
// which FireToQuiescence and FireEvent try transitions.
class PetriNet {
 public:
  // Throws PetriNetError for duplicate or empty ids, arcs to unknown places, weights <= 0, a place
  // listed twice on one side of a transition, a place both read and consumed/produced by the same
  // transition, an empty category, or a place in two categories.
  PetriNet(std::string name, std::vector<Place> places, std::vector<Category> categories,
           std::vector<Transition> transitions);

  const std::string& name() const { return name_; }
  const std::vector<Place>& places() const { return places_; }
  const std::vector<Category>& categories() const { return categories_; }
  const std::vector<Transition>& transitions() const { return transitions_; }

  std::optional<int> PlaceIndex(std::string_view id) const;
  std::optional<int> TransitionIndex(std::string_view id) const;
  std::optional<int> CategoryIndex(std::string_view id) const;
  // The category holding `place`, or -1 when it is in none.
  int CategoryOf(int place) const { return category_of_[place]; }
  // Like the above but throws PetriNetError naming the missing id.
  int PlaceAt(std::string_view id) const;
  int TransitionAt(std::string_view id) const;

  // Transitions whose token flow in or out of some category does not balance, one message each
  // (empty when every transition conserves every category's token count).
  std::vector<std::string> UnbalancedTransitions() const;

 private:
  std::string name_;
  std::vector<Place> places_;
  std::vector<Category> categories_;
  std::vector<Transition> transitions_;
  std::vector<int> category_of_;
};

}  // namespace dsloc
