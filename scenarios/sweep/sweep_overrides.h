// The scenario parameters a sweep may override, their valid values, and how each one is applied
// to a loaded scenario. Source: dsloc sweep schema (scenarios/sweeps/README.md).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "scenarios/run_scenario.h"

namespace dsloc {

// Every override name, sorted.
const std::vector<std::string>& SweepOverrideNames();
bool IsSweepOverride(const std::string& name);
// Empty when `v` is a valid value of `name`, else what is expected ("an integer in [10, 100000]").
std::string CheckOverrideValue(const std::string& name, double v);
// The scenario with the override applied; an empty string in `error` means it applied (errors:
// a crowd larger than the scenario's, an omni-drive key on a differential robot, ...).
struct OverrideResult {
  RunScenario scenario;
  std::string error;
};
OverrideResult ApplyOverride(RunScenario s, const std::string& name, double v);

}  // namespace dsloc
