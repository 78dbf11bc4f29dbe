// Enabling and firing rules of a plain P/T net with read arcs, external events and quiescence.
// Source: Murata (1989) §II firing rule; Lee & Chung (2006) §III-A (t1-t8 events, t9-t17 actions).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/petri/marking.h"
#include "core/petri/petri_net.h"

namespace dsloc {

// t is enabled when every input and read place holds at least the arc weight.
bool IsEnabled(const PetriNet& net, const Marking& m, int t);

// All enabled transitions (external and internal), in declared order.
std::vector<int> EnabledTransitions(const PetriNet& net, const Marking& m);

// Fires t and checks the category invariant on the result. Throws PetriNetError when t is not
// enabled or the new marking breaks the invariant.
Marking Fire(const PetriNet& net, const Marking& m, int t);

struct EventOutcome {
  Marking marking;
  std::optional<int> fired;  // the transition that fired; empty when none of the event's
                             // transitions was enabled (e.g. Poly while already in P1)
};

// Fires the first enabled external transition (declared order) whose event is `event`.
// Throws PetriNetError when no transition of the net carries that event at all.
EventOutcome FireEvent(const PetriNet& net, const Marking& m, std::string_view event);

struct QuiescenceOutcome {
  Marking marking;
  std::vector<int> fired;  // in firing order
  bool quiescent = true;   // false: max_firings reached with a transition still enabled (livelock)
};

// Repeatedly fires the first enabled internal transition in declared order (the scan restarts at
// the first transition after every firing) until none is enabled or max_firings have fired.
// Each firing checks the category invariant (see Fire).
QuiescenceOutcome FireToQuiescence(const PetriNet& net, const Marking& m, int max_firings);

}  // namespace dsloc
