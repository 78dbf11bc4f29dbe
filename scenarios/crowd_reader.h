// Reads a scenario's `pedestrians` mapping: walkers, groups, spawners, gatherings, force params.
// Source: dsloc scenario schema (scenarios/README.md); sim/crowd_spec.h.
#pragma once

#include "core/io/yaml_map.h"
#include "scenarios/place_check.h"
#include "sim/crowd_spec.h"

namespace dsloc {

// Every key validated; every start, route and gather point checked against `places` (null: the
// points are not checked). Calls m.Finish().
CrowdSpec ReadCrowdChecked(YamlMap m, const PlaceCheck* places);

}  // namespace dsloc
