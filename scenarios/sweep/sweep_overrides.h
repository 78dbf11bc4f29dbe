// The scenario parameters a sweep may override, and how a point of them is applied: keys of the
// scenario and robot files are written into the files' YAML and read by the scenario loader (its
// rules and messages), crowd.size and the localization keys of the table are set on the loaded
// scenario. Source: dsloc sweep schema (scenarios/sweeps/README.md);
// core/localizer/localizer_keys.h.
#pragma once

#include <string>
#include <vector>

#include "scenarios/run_scenario.h"
#include "scenarios/sweep/sweep_spec.h"

namespace dsloc {

// A parameter that is a key of the scenario file or of its robot file.
struct FileParameter {
  const char* name;                // the sweep's name, e.g. "laser.noise_sd"
  bool robot_file;                 // false: the scenario file
  std::vector<const char*> paths;  // YAML key paths set to the value (YamlSet::path)
  const char* doc;
  int drive = -1;  // -1 any robot, else the DriveType it applies to
};

// Every file parameter, sorted by name.
const std::vector<FileParameter>& FileParameters();
// Every override name, sorted: file parameters, crowd.size and the localization keys.
const std::vector<std::string>& SweepOverrideNames();
bool IsSweepOverride(const std::string& name);
// Empty when `v` can be a value of `name` on any scenario, else what is expected; file
// parameters are only checked to be finite here (the loader checks them on each scenario).
std::string CheckOverrideValue(const std::string& name, double v);

// The scenario at `point`; an empty string in `error` means it applied (a loader error names
// the scenario or robot file and key; others: a crowd larger than the scenario's, a key of the
// other drive type, a value out of a key's range).
struct OverrideResult {
  RunScenario scenario;
  std::string error;
};
OverrideResult ApplyPoint(const RunScenario& base, const SweepPoint& point);
OverrideResult ApplyOverride(const RunScenario& base, const std::string& name, double v);

// The file parameters of a point as the patch LoadRunScenario takes (empty: none).
ScenarioPatch PatchOf(const SweepPoint& point);
// The point without its file parameters.
SweepPoint LoadedPart(const SweepPoint& point);
// Checks the loaded part of a point on `s` without copying it ("" when it applies).
std::string CheckLoadedPart(const RunScenario& s, const SweepPoint& loaded);

}  // namespace dsloc
