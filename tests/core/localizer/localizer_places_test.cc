// Tests of the localizer's check of the net: every place and event it uses must exist.
// Source: core/localizer/localizer_places.h, core/petri/localization_net.h.
#include "core/localizer/localizer_places.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <optional>
#include <regex>
#include <stdexcept>
#include <string>

#include "core/io/petri_net_yaml.h"
#include "core/localizer/discrete_status_localizer.h"
#include "core/petri/localization_net.h"

namespace dsloc {
namespace {

// The built-in net's text with `pattern` replaced.
LoadedPetriNet Edited(const std::string& pattern, const std::string& replacement) {
  const std::string text(LocalizationNetYamlText());
  return ParsePetriNetYaml(std::regex_replace(text, std::regex(pattern), replacement), "edited");
}

void ExpectRejected(const LoadedPetriNet& net, const std::string& missing) {
  try {
    ResolveLocalizerPlaces(net.net);
    ADD_FAILURE() << "accepted a net without " << missing;
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("'" + missing + "'"));
  }
}

TEST(LocalizerPlaces, TheBuiltInNetHasEveryPlaceAndEvent) {
  const LoadedPetriNet net = LoadLocalizationNet();
  const LocalizerPlaces p = ResolveLocalizerPlaces(net.net);
  EXPECT_EQ(net.net.places()[static_cast<std::size_t>(p.unreliable)].id, "P8");
  EXPECT_EQ(net.net.places()[static_cast<std::size_t>(p.static_scene)].id, "P3");
  EXPECT_EQ(net.net.places()[static_cast<std::size_t>(p.from_localizer)].id, "P16");
  EXPECT_EQ(net.net.places()[static_cast<std::size_t>(p.path_tracking)].id, "P12");
}

TEST(LocalizerPlaces, AMissingPlaceOrEventIsNamed) {
  ExpectRejected(Edited("\\bP8\\b", "P8x"), "P8");
  ExpectRejected(Edited("\\bP16\\b", "P16x"), "P16");
  ExpectRejected(Edited("event: Nrel\\b", "event: NotRel"), "Nrel");
  ExpectRejected(Edited("event: InitialPose\\b", "event: Init"), "InitialPose");
}

TEST(LocalizerPlaces, TheLocalizerRefusesSuchANetAndOutOfRangeParameters) {
  const OccupancyGrid room(40, 30, 0.1, {}, Cell::kFree);
  const auto make = [&room](LoadedPetriNet net, const LocalizerParams& p) {
    return DiscreteStatusLocalizer(room, std::nullopt, std::move(net.net), std::move(net.initial),
                                   p, 1);
  };
  EXPECT_THROW(make(Edited("\\bP11\\b", "P11x"), {}), std::invalid_argument);
  EXPECT_NO_THROW(make(LoadLocalizationNet(), {}));
  LocalizerParams p;
  p.resample_ess_fraction = 2.0;
  EXPECT_THROW(make(LoadLocalizationNet(), p), std::invalid_argument);
  p = {};
  p.lost.lost_long_percent = -5.0;
  EXPECT_THROW(make(LoadLocalizationNet(), p), std::invalid_argument);
  p = {};
  p.counts.local_samples = 0;
  EXPECT_THROW(make(LoadLocalizationNet(), p), std::invalid_argument);
}

}  // namespace
}  // namespace dsloc
