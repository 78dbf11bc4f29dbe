// The places and events of the localization net the localizer uses.
// Source: Lee & Chung (2006) Fig. 3 / Table II.
#include "core/localizer/localizer_places.h"

#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "core/petri/localization_net.h"

namespace dsloc {
namespace {

int PlaceOf(const PetriNet& net, std::string_view id) {
  const std::optional<int> i = net.PlaceIndex(id);
  if (!i) {
    throw std::invalid_argument("localization net '" + net.name() + "' has no place '" +
                                std::string(id) + "' (the localizer reads it)");
  }
  return *i;
}

void RequireEvent(const PetriNet& net, std::string_view event) {
  for (const Transition& t : net.transitions()) {
    if (t.event == event) return;
  }
  throw std::invalid_argument("localization net '" + net.name() + "' has no transition of event '" +
                              std::string(event) + "' (the localizer reports it)");
}

}  // namespace

LocalizerPlaces ResolveLocalizerPlaces(const PetriNet& net) {
  for (const std::string_view e :
       {net_event::kPoly, net_event::kNpoly, net_event::kStatic, net_event::kDynamic,
        net_event::kLocal, net_event::kGlobal, net_event::kReliable, net_event::kNotReliable,
        net_event::kInitialPose}) {
    RequireEvent(net, e);
  }
  return {PlaceOf(net, net_place::kStatic),       PlaceOf(net, net_place::kLocalTracking),
          PlaceOf(net, net_place::kUnreliable),   PlaceOf(net, net_place::kRisfAsfUpdate),
          PlaceOf(net, net_place::kRisfUpdate),   PlaceOf(net, net_place::kSkipUpdate),
          PlaceOf(net, net_place::kPathTracking), PlaceOf(net, net_place::kFromInitial),
          PlaceOf(net, net_place::kFromOdometry), PlaceOf(net, net_place::kFromLocalizer)};
}

}  // namespace dsloc
