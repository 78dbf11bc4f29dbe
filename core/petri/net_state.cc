// A net with its current marking and a firing log.
// Source: the localization net of core/petri/README.md.
#include "core/petri/net_state.h"

#include <algorithm>

#include "core/petri/petri_error.h"

namespace dsloc {

NetState::NetState(PetriNet net, Marking initial)
    : net_(std::move(net)), marking_(std::move(initial)) {
  CheckCategories(net_, marking_, "initial marking of net " + net_.name());
}

void NetState::Record(int transition, std::string cause) {
  log_.push_back({next_sequence_++, transition, std::move(cause), marking_});
}

bool NetState::HandleEvent(std::string_view event) {
  EventOutcome r = dsloc::FireEvent(net_, marking_, event);
  if (!r.fired) return false;
  marking_ = std::move(r.marking);
  Record(*r.fired, std::string(event));
  return true;
}

int NetState::Settle(int max_firings) {
  const Marking start = marking_;
  const QuiescenceOutcome r = FireToQuiescence(net_, marking_, max_firings);
  if (!r.quiescent) {
    // Name the transitions of the cycle (those in the last max_firings/2 firings), sorted by id.
    std::vector<std::string> ids;
    for (std::size_t i = r.fired.size() / 2; i < r.fired.size(); ++i) {
      ids.push_back(net_.transitions()[r.fired[i]].id);
    }
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    std::string list;
    for (const auto& id : ids) list += (list.empty() ? "" : ", ") + id;
    throw PetriNetError("net " + net_.name() + ": no quiescence after " +
                        std::to_string(max_firings) + " firings from " + start.ToString(net_) +
                        " (livelock among " + list + ")");
  }
  Marking m = start;
  for (int t : r.fired) {
    m = dsloc::Fire(net_, m, t);
    marking_ = m;
    Record(t, "quiescence");
  }
  return static_cast<int>(r.fired.size());
}

void NetState::Fire(std::string_view transition_id) {
  const int t = net_.TransitionAt(transition_id);
  marking_ = dsloc::Fire(net_, marking_, t);
  Record(t, "direct");
}

}  // namespace dsloc
