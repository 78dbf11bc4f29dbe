// The localization net of Lee & Chung (2006): its embedded YAML text, event and place names.
// Source: the paper's Fig. 3 / Table II, as reconstructed in core/petri/localization_net.yaml.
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

// Places of the localization net the localizer reads (Fig. 3 / Table II).
namespace net_place {
inline constexpr std::string_view kStatic = "P3";          // set 2: static environment
inline constexpr std::string_view kLocalTracking = "P5";   // set 3: local tracking
inline constexpr std::string_view kUnreliable = "P8";      // set 4: estimate not reliable
inline constexpr std::string_view kRisfAsfUpdate = "P9";   // set 5: RISF+ASF update
inline constexpr std::string_view kRisfUpdate = "P10";     // set 5: RISF update
inline constexpr std::string_view kSkipUpdate = "P11";     // set 5: prediction only
inline constexpr std::string_view kPathTracking = "P12";   // set 6: planned path tracking
inline constexpr std::string_view kFromInitial = "P14";    // set 7: position from initial setting
inline constexpr std::string_view kFromOdometry = "P15";   // set 7: position from odometry
inline constexpr std::string_view kFromLocalizer = "P16";  // set 7: position from localizer
}  // namespace net_place

}  // namespace dsloc
