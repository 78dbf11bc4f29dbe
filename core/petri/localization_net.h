// The localization net of Lee & Chung (2006) Fig. 3 / Table II: embedded YAML text and event names.
// Source: core/petri/localization_net.yaml (embedded at build time); DESIGN.md reconstruction.
#pragma once

#include <string_view>

namespace dsloc {

// The text of core/petri/localization_net.yaml as it was when the library was built. Parse it with
// LoadLocalizationNet() (core/io/petri_net_yaml.h); no file system access is needed.
std::string_view LocalizationNetYamlText();

// The name used for the embedded text in error messages and logs.
inline constexpr std::string_view kLocalizationNetSource = "core/petri/localization_net.yaml";

// External events of the localization net (the `event:` of t1-t8 and t14).
namespace net_event {
inline constexpr std::string_view kPoly = "Poly";                // t1: P2 -> P1
inline constexpr std::string_view kNpoly = "Npoly";              // t2: P1 -> P2
inline constexpr std::string_view kStatic = "SE";                // t3: P4 -> P3
inline constexpr std::string_view kDynamic = "DE";               // t4: P3 -> P4
inline constexpr std::string_view kLocal = "Loc";                // t5: P6 -> P5
inline constexpr std::string_view kGlobal = "Glo";               // t6: P5 -> P6
inline constexpr std::string_view kReliable = "Rel";             // t7: P8 -> P7
inline constexpr std::string_view kNotReliable = "Nrel";         // t8: P7 -> P8
inline constexpr std::string_view kInitialPose = "InitialPose";  // t14: P15/P16/P17 -> P14
}  // namespace net_event

}  // namespace dsloc
