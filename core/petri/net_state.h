// A net with its current marking and a firing log: the object a localizer keeps between updates.
// Source: the localization net of core/petri/README.md; firing rules in core/petri/firing.h.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/petri/firing.h"
#include "core/petri/marking.h"
#include "core/petri/petri_net.h"

namespace dsloc {

struct FiringRecord {
  std::uint64_t sequence = 0;  // 0, 1, 2, ... over the life of the NetState
  int transition = 0;
  std::string cause;  // the event name, "quiescence" or "direct"
  Marking after;
  bool operator==(const FiringRecord&) const = default;
};

class NetState {
 public:
  static constexpr int kDefaultMaxFirings = 1000;

  // Throws PetriNetError when `initial` breaks the category invariant.
  NetState(PetriNet net, Marking initial);

  const PetriNet& net() const { return net_; }
  const Marking& marking() const { return marking_; }
  const std::vector<FiringRecord>& log() const { return log_; }
  bool Has(std::string_view place_id) const { return marking_[net_.PlaceAt(place_id)] > 0; }

  // Fires the first enabled transition of `event`; returns false (and logs nothing) when none is
  // enabled, i.e. the situation already holds. Throws for an event the net does not know.
  bool HandleEvent(std::string_view event);
  // Fires internal transitions to quiescence; returns the number fired. Throws PetriNetError
  // naming the transitions involved when max_firings is reached (livelock).
  int Settle(int max_firings = kDefaultMaxFirings);
  // Fires one named transition (external or internal); throws when it is not enabled.
  void Fire(std::string_view transition_id);
  // Drops the log (e.g. after the caller has recorded it); the sequence numbers keep counting.
  void ClearLog() { log_.clear(); }

 private:
  void Record(int transition, std::string cause);

  PetriNet net_;
  Marking marking_;
  std::vector<FiringRecord> log_;
  std::uint64_t next_sequence_ = 0;
};

}  // namespace dsloc
