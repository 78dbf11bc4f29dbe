// The places and events of the localization net the localizer uses, checked and resolved once.
// Source: Lee & Chung (2006) Fig. 3 / Table II; the names in core/petri/localization_net.h.
#pragma once

#include "core/petri/petri_net.h"

namespace dsloc {

// Indices into the net's places (net_place::*).
struct LocalizerPlaces {
  int static_scene, local, unreliable, risf_asf, risf, skip, path_tracking, from_initial,
      from_odometry, from_localizer;
};

// Throws std::invalid_argument naming the first place or event (net_event::*) `net` lacks.
LocalizerPlaces ResolveLocalizerPlaces(const PetriNet& net);

}  // namespace dsloc
