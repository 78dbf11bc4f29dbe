// Applies sweep overrides to a scenario: file parameters through the scenario loader, then
// crowd.size and every localization key of the table. Source: dsloc sweep schema
// (scenarios/sweeps/README.md); core/localizer/localizer_keys.h.
#include "scenarios/sweep/sweep_overrides.h"

#include <algorithm>
#include <cmath>

#include "core/localizer/localizer_key_text.h"

namespace dsloc {
namespace {

constexpr int kDiff = static_cast<int>(DriveType::kDifferential);
constexpr int kOmni = static_cast<int>(DriveType::kOmni);

const FileParameter* FindFile(const std::string& name) {
  for (const FileParameter& f : FileParameters()) {
    if (name == f.name) return &f;
  }
  return nullptr;
}

bool IsFileParameter(const std::string& name) { return FindFile(name) != nullptr; }

std::string CheckCrowd(double v) {
  return std::floor(v) == v && v >= 0 && v <= 10000 ? "" : "an integer in [0, 10000]";
}

}  // namespace

const std::vector<FileParameter>& FileParameters() {
  static const std::vector<FileParameter> table = [] {
    std::vector<FileParameter> t = {
        {"behaviour.explore_speed", false, {"behaviour.explore_speed"}, "speed while exploring"},
        {"behaviour.speed", false, {"behaviour.speed"}, "speed on planned paths"},
        {"crowd.mean_speed",
         false,
         {"pedestrians.mean_speed"},
         "mean of the sampled walker speeds (walkers without their own speed)"},
        {"crowd.speed",
         false,
         {"pedestrians.walkers[*].speed", "pedestrians.groups[*].speed",
          "pedestrians.spawners[*].speed", "pedestrians.gatherings[*].speed"},
         "the speed of every walker, group, spawner and gathering"},
        {"crowd.speed_sd", false, {"pedestrians.speed_sd"}, "sd of the sampled walker speeds"},
        {"duration", false, {"duration"}, "run length (s)"},
        {"laser.dropout", true, {"lasers[*].dropout"}, "probability a beam reports no return"},
        {"laser.fov_deg", true, {"lasers[*].fov_deg"}, "field of view (deg)"},
        {"laser.noise_sd", true, {"lasers[*].noise_sd"}, "Gaussian range noise (m)"},
        {"laser.range_max", true, {"lasers[*].range_max"}, "maximum range (m)"},
        {"laser.range_min", true, {"lasers[*].range_min"}, "minimum range (m)"},
        {"laser.rate_hz", true, {"lasers[*].rate_hz"}, "scan rate (Hz)"},
        {"laser.resolution_deg", true, {"lasers[*].resolution_deg"}, "angle between beams"},
        {"localization.map_resolution",
         false,
         {"localization.map_resolution"},
         "cell size of the localizer's map (m)"},
        {"odometry.encoder_ticks_per_rev",
         true,
         {"odometry.encoder_ticks_per_rev"},
         "encoder quantization (0: none)"},
        {"odometry.left_wheel_scale",
         true,
         {"odometry.left_wheel_scale"},
         "left wheel radius, actual/nominal",
         kDiff},
        {"odometry.placement_radius_scale",
         true,
         {"odometry.placement_radius_scale"},
         "wheel placement radius, actual/nominal",
         kOmni},
        {"odometry.right_wheel_scale",
         true,
         {"odometry.right_wheel_scale"},
         "right wheel radius, actual/nominal",
         kDiff},
        {"odometry.slip_k", true, {"odometry.slip_k"}, "wheel slip (sqrt(m))"},
        {"odometry.wheel_base_scale",
         true,
         {"odometry.wheel_base_scale"},
         "track width, actual/nominal",
         kDiff},
        {"robot.mass", true, {"mass"}, "mass (kg)"},
        {"robot.max_angular", true, {"limits.max_angular"}, "angular speed limit (rad/s)"},
        {"robot.max_angular_accel",
         true,
         {"limits.max_angular_accel"},
         "angular acceleration limit (rad/s^2)"},
        {"robot.max_linear", true, {"limits.max_linear"}, "speed limit (m/s)"},
        {"robot.max_linear_accel", true, {"limits.max_linear_accel"}, "acceleration limit (m/s^2)"},
        {"robot.wheel_radius", true, {"wheels.radius"}, "wheel radius (m)"},
    };
    return t;
  }();
  return table;
}

const std::vector<std::string>& SweepOverrideNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n = {"crowd.size"};
    for (const FileParameter& f : FileParameters()) n.emplace_back(f.name);
    for (const LocalizerKey& k : LocalizerKeys()) n.emplace_back(k.name);
    std::sort(n.begin(), n.end());
    return n;
  }();
  return names;
}

bool IsSweepOverride(const std::string& name) {
  return name == "crowd.size" || IsFileParameter(name) || FindLocalizerKey(name) != nullptr;
}

std::string CheckOverrideValue(const std::string& name, double v) {
  if (const LocalizerKey* k = FindLocalizerKey(name)) return CheckKeyValue(*k, v);
  if (!std::isfinite(v)) return "a finite number";
  if (name == "crowd.size") return CheckCrowd(v);
  if (IsFileParameter(name)) return "";
  return "a known parameter";
}

ScenarioPatch PatchOf(const SweepPoint& point) {
  ScenarioPatch patch;
  for (const auto& [name, v] : point) {
    const FileParameter* f = FindFile(name);
    if (!f) continue;
    for (const char* path : f->paths) {
      (f->robot_file ? patch.robot : patch.scenario).push_back({path, FormatValue(v)});
    }
  }
  return patch;
}

SweepPoint LoadedPart(const SweepPoint& point) {
  SweepPoint rest;
  for (const auto& kv : point) {
    if (!IsFileParameter(kv.first)) rest.push_back(kv);
  }
  return rest;
}

std::string CheckLoadedPart(const RunScenario& s, const SweepPoint& loaded) {
  LocalizerParams p = s.localizer;
  for (const auto& [name, v] : loaded) {
    const std::string bad = CheckOverrideValue(name, v);
    if (!bad.empty()) return "expected " + bad;
    if (const LocalizerKey* k = FindLocalizerKey(name)) {
      k->set(p, v);
    } else if (name == "crowd.size" &&
               static_cast<std::size_t>(v) > s.sim.config.crowd.walkers.size()) {
      return "the scenario has only " + std::to_string(s.sim.config.crowd.walkers.size()) +
             " pedestrians";
    }
  }
  const std::string spread = CheckSpreadBound(p);
  return spread.empty() ? "" : "expected " + spread;
}

OverrideResult ApplyPoint(const RunScenario& base, const SweepPoint& point) {
  OverrideResult r;
  for (const auto& [name, v] : point) {
    const std::string bad = CheckOverrideValue(name, v);
    if (!bad.empty()) {
      r.error = "expected " + bad;
      return r;
    }
    const FileParameter* f = FindFile(name);
    if (f && f->drive >= 0 && f->drive != static_cast<int>(base.sim.config.robot.drive)) {
      r.error = "applies to " + std::string(f->drive == kDiff ? "differential" : "omni") +
                "-drive robots only (" + base.sim.config.robot.name + " is " +
                (f->drive == kDiff ? "omni" : "differential") + "-drive)";
      return r;
    }
  }
  const ScenarioPatch patch = PatchOf(point);
  if (patch.scenario.empty() && patch.robot.empty()) {
    r.scenario = base;
  } else {
    try {
      r.scenario = LoadRunScenario(base.sim.file, patch);
    } catch (const InputError& e) {
      r.error = e.what();
      return r;
    }
  }
  const SweepPoint loaded = LoadedPart(point);
  r.error = CheckLoadedPart(r.scenario, loaded);
  if (!r.error.empty()) return r;
  for (const auto& [name, v] : loaded) {
    if (const LocalizerKey* k = FindLocalizerKey(name)) {
      k->set(r.scenario.localizer, v);
    } else if (name == "crowd.size") {
      r.scenario.sim.config.crowd.walkers.resize(static_cast<std::size_t>(v));  // the first n
    }
  }
  return r;
}

OverrideResult ApplyOverride(const RunScenario& base, const std::string& name, double v) {
  return ApplyPoint(base, {{name, v}});
}

}  // namespace dsloc
