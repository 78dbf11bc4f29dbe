// The Petri-net categories as the panel draws them: per category its label, place ids and labels.
// Source: core/petri (the localization net of Lee & Chung 2006, Fig. 3 / Table II).
#pragma once

// This header does not include core/petri/petri_net.h: its dsloc::Arc clashes with the
// dsloc::Arc of sim/world_description.h, so the two may not meet in one translation unit.
#include <string>
#include <vector>

namespace dsloc {

class PetriNet;

struct NetCategoryDraw {
  std::string label;                      // e.g. "robot position"
  std::vector<std::string> place_ids;     // e.g. "P14" .. "P17", declaration order
  std::vector<std::string> place_labels;  // e.g. "position from localizer"
};

std::vector<NetCategoryDraw> CategoriesOf(const PetriNet& net);
// The categories of the built-in localization net (core/petri/localization_net.yaml).
std::vector<NetCategoryDraw> LocalizationNetCategories();

}  // namespace dsloc
