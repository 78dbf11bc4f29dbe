// Feature map files: YAML list of line features (rho, theta, extent) in the map frame.
// Source: dsloc format for Lee & Chung (2006) Sec. II-B pre-registered features.
#pragma once

#include <string>

#include "core/features/feature_map.h"

namespace dsloc {

// Format:
//   lines:
//     - {rho: 1.5, theta: 0.0, extent: [-2.0, 3.0]}   # m, rad in [-pi, pi], m along the line
// rho >= 0, extent[0] < extent[1]; unknown keys are rejected. Throws InputError with
// file:line:col and the key path (e.g. lines[2].extent).
FeatureMap LoadFeatureMap(const std::string& path);
void SaveFeatureMap(const FeatureMap& map, const std::string& path);

}  // namespace dsloc
