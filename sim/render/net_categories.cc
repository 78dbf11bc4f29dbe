// The Petri-net categories as the panel draws them.
// Source: core/petri (the localization net of Lee & Chung 2006).
#include "sim/render/net_categories.h"

#include "core/io/petri_net_yaml.h"
#include "core/petri/petri_net.h"

namespace dsloc {

std::vector<NetCategoryDraw> CategoriesOf(const PetriNet& net) {
  std::vector<NetCategoryDraw> out;
  for (const Category& c : net.categories()) {
    NetCategoryDraw d;
    d.label = c.label;
    for (int p : c.places) {
      d.place_ids.push_back(net.places()[static_cast<std::size_t>(p)].id);
      d.place_labels.push_back(net.places()[static_cast<std::size_t>(p)].label);
    }
    out.push_back(std::move(d));
  }
  return out;
}

std::vector<NetCategoryDraw> LocalizationNetCategories() {
  return CategoriesOf(LoadLocalizationNet().net);
}

}  // namespace dsloc
