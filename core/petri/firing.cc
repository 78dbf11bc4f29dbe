// Enabling and firing rules of a plain P/T net with read arcs, external events and quiescence.
// Source: Murata (1989) §II firing rule.
#include "core/petri/firing.h"

#include "core/petri/petri_error.h"

namespace dsloc {
namespace {

bool Covers(const Marking& m, const std::vector<Arc>& arcs) {
  for (const Arc& a : arcs) {
    if (m[a.place] < a.weight) return false;
  }
  return true;
}

std::optional<int> FirstEnabledInternal(const PetriNet& net, const Marking& m) {
  const auto& ts = net.transitions();
  for (std::size_t t = 0; t < ts.size(); ++t) {
    if (!ts[t].external() && IsEnabled(net, m, static_cast<int>(t))) return static_cast<int>(t);
  }
  return std::nullopt;
}

}  // namespace

bool IsEnabled(const PetriNet& net, const Marking& m, int t) {
  if (m.size() != net.places().size()) {
    throw PetriNetError("marking size " + std::to_string(m.size()) + " does not fit net " +
                        net.name());
  }
  const Transition& tr = net.transitions().at(t);
  return Covers(m, tr.inputs) && Covers(m, tr.reads);
}

std::vector<int> EnabledTransitions(const PetriNet& net, const Marking& m) {
  std::vector<int> out;
  for (std::size_t t = 0; t < net.transitions().size(); ++t) {
    if (IsEnabled(net, m, static_cast<int>(t))) out.push_back(static_cast<int>(t));
  }
  return out;
}

Marking Fire(const PetriNet& net, const Marking& m, int t) {
  const Transition& tr = net.transitions().at(t);
  if (!IsEnabled(net, m, t)) {
    throw PetriNetError("transition " + tr.id + " is not enabled in marking " + m.ToString(net));
  }
  std::vector<int> tokens = m.tokens();
  for (const Arc& a : tr.inputs) tokens[a.place] -= a.weight;
  for (const Arc& a : tr.outputs) tokens[a.place] += a.weight;
  Marking next(std::move(tokens));
  CheckCategories(net, next, "after firing " + tr.id + " in " + m.ToString(net));
  return next;
}

EventOutcome FireEvent(const PetriNet& net, const Marking& m, std::string_view event) {
  bool known = false;
  const auto& ts = net.transitions();
  for (std::size_t t = 0; t < ts.size(); ++t) {
    if (ts[t].event != event) continue;
    known = true;
    if (IsEnabled(net, m, static_cast<int>(t))) {
      return {Fire(net, m, static_cast<int>(t)), static_cast<int>(t)};
    }
  }
  if (!known) {
    throw PetriNetError("net " + net.name() + " has no transition for event '" +
                        std::string(event) + "'");
  }
  return {m, std::nullopt};
}

QuiescenceOutcome FireToQuiescence(const PetriNet& net, const Marking& m, int max_firings) {
  QuiescenceOutcome out{m, {}, true};
  while (const auto t = FirstEnabledInternal(net, out.marking)) {
    if (static_cast<int>(out.fired.size()) >= max_firings) {
      out.quiescent = false;
      break;
    }
    out.marking = Fire(net, out.marking, *t);
    out.fired.push_back(*t);
  }
  return out;
}

}  // namespace dsloc
