// The point and seed sections of a sweep spec: grid axes (lists or {from, to, step}), explicit
// point lists and seeds, read from YAML with file:line:col errors. Source:
// scenarios/sweeps/README.md.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <vector>

#include "core/io/yaml_map.h"
#include "scenarios/sweep/sweep_spec.h"

namespace dsloc {

// The cartesian product of the axes, first axis outermost; points sorted by name.
std::vector<SweepPoint> ReadSweepGrid(const std::string& file, const YAML::Node& grid);
std::vector<SweepPoint> ReadSweepList(const std::string& file, const YAML::Node& list);
// `n` is m's "seeds" node: {from, count} or a list of distinct seeds.
std::vector<std::uint64_t> ReadSweepSeeds(YamlMap& m, const YAML::Node& n, const std::string& file);

}  // namespace dsloc
