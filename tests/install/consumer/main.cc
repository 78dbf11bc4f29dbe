// A consumer of the installed dsloc package: one update of the localizer in a walled 4 m room.
// Source: the public headers of core/localizer and core/io (built-in localization net).
#include <iostream>
#include <numbers>

#include "core/io/petri_net_yaml.h"
#include "core/localizer/discrete_status_localizer.h"

int main() {
  dsloc::OccupancyGrid map(80, 80, 0.05, {}, dsloc::Cell::kFree);
  for (int i = 0; i < 80; ++i) {
    for (const dsloc::CellIndex c : {dsloc::CellIndex{i, 0}, {i, 79}, {0, i}, {79, i}}) {
      map.Set(c, dsloc::Cell::kOccupied);
    }
  }
  dsloc::LoadedPetriNet net = dsloc::LoadLocalizationNet();
  dsloc::DiscreteStatusLocalizer localizer(map, std::nullopt, std::move(net.net),
                                           std::move(net.initial), dsloc::LocalizerParams{}, 1);
  const double pi = std::numbers::pi;
  const dsloc::LaserScan scan{-pi / 2, pi / 180, 0.1, 8.0, std::vector<double>(181, 2.0)};
  const dsloc::LocalizerStep step = localizer.Update({}, scan);
  std::cout << step.samples << " samples, " << step.marking.size() << " places marked\n";
  return step.samples > 0 && !step.marking.empty() ? 0 : 1;
}
