// A localizer with the built-in localization net started at a known pose (P14), for tests.
// Source: tests only (core/localizer/discrete_status_localizer.h, core/io/petri_net_yaml.h).
#pragma once

#include <cstdint>
#include <optional>
#include <utility>

#include "core/io/petri_net_yaml.h"
#include "core/localizer/discrete_status_localizer.h"

namespace dsloc::testing_steps {

// The tracking tests' settings in a small room: global above 0.5 m^2, 200 local samples.
inline LocalizerParams RoomTrackingParams() {
  LocalizerParams p;
  p.thresholds.variance_m2 = 0.5;
  p.counts.local_samples = 200;
  return p;
}

// No feature map; `seed` seeds the localizer's streams.
inline DiscreteStatusLocalizer KnownStartLocalizer(const OccupancyGrid& map,
                                                   const LocalizerParams& params,
                                                   std::uint64_t seed, const Pose2& start) {
  LoadedPetriNet net = LoadLocalizationNet();
  return DiscreteStatusLocalizer(map, std::nullopt, std::move(net.net), std::move(net.initial),
                                 params, seed, start);
}

}  // namespace dsloc::testing_steps
