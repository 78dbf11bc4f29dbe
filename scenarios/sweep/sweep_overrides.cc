// Applies sweep overrides to a loaded scenario: the simulation's, and every localization key of
// the table. Source: dsloc sweep schema (scenarios/sweeps/README.md);
// core/localizer/localizer_keys.h.
#include "scenarios/sweep/sweep_overrides.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/localizer/localizer_key_text.h"

namespace dsloc {
namespace {

enum class Kind { kNonNegative, kScale, kCrowd };

struct OverrideInfo {
  const char* name;
  Kind kind;
};

// The overrides of the simulation (every localization key of the table is one too). Sorted.
constexpr OverrideInfo kSimOverrides[] = {
    {"crowd.size", Kind::kCrowd},
    {"laser.noise_sd", Kind::kNonNegative},
    {"odometry.left_wheel_scale", Kind::kScale},
    {"odometry.right_wheel_scale", Kind::kScale},
    {"odometry.slip_k", Kind::kNonNegative},
    {"odometry.wheel_base_scale", Kind::kScale},
};

const OverrideInfo* FindSim(const std::string& name) {
  for (const auto& o : kSimOverrides) {
    if (name == o.name) return &o;
  }
  return nullptr;
}

std::string CheckSimValue(const OverrideInfo& o, double v) {
  if (!std::isfinite(v)) return "a finite number";
  switch (o.kind) {
    case Kind::kNonNegative:
      return v >= 0 ? "" : "a number >= 0";
    case Kind::kScale:
      return v >= 0.5 && v <= 2.0 ? "" : "a scale factor in [0.5, 2]";
    case Kind::kCrowd:
      return std::floor(v) == v && v >= 0 && v <= 10000 ? "" : "an integer in [0, 10000]";
  }
  return "a known parameter";
}

}  // namespace

const std::vector<std::string>& SweepOverrideNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& o : kSimOverrides) n.emplace_back(o.name);
    for (const LocalizerKey& k : LocalizerKeys()) n.emplace_back(k.name);
    std::sort(n.begin(), n.end());
    return n;
  }();
  return names;
}

bool IsSweepOverride(const std::string& name) {
  return FindSim(name) != nullptr || FindLocalizerKey(name) != nullptr;
}

std::string CheckOverrideValue(const std::string& name, double v) {
  if (const LocalizerKey* k = FindLocalizerKey(name)) return CheckKeyValue(*k, v);
  if (const OverrideInfo* o = FindSim(name)) return CheckSimValue(*o, v);
  return "a known parameter";
}

OverrideResult ApplyOverride(RunScenario s, const std::string& name, double v) {
  OverrideResult r;
  const std::string bad = CheckOverrideValue(name, v);
  if (!bad.empty()) {
    r.error = "expected " + bad;
    r.scenario = std::move(s);
    return r;
  }
  RobotDescription& robot = s.sim.config.robot;
  if (const LocalizerKey* k = FindLocalizerKey(name)) {
    LocalizerParams& p = s.localizer;
    k->set(p, v);
    const std::string spread = CheckSpreadBound(p);
    if (!spread.empty()) r.error = "expected " + spread;
  } else if (name == "laser.noise_sd") {
    for (auto& l : robot.lasers) l.noise_sd = v;
  } else if (name == "odometry.slip_k") {
    robot.odometry.slip_k = v;
  } else if (robot.drive != DriveType::kDifferential &&
             (name == "odometry.left_wheel_scale" || name == "odometry.right_wheel_scale" ||
              name == "odometry.wheel_base_scale")) {
    r.error = "applies to differential-drive robots only (" + robot.name + " is omni-drive)";
  } else if (name == "odometry.left_wheel_scale") {
    robot.odometry.left_wheel_scale = v;
  } else if (name == "odometry.right_wheel_scale") {
    robot.odometry.right_wheel_scale = v;
  } else if (name == "odometry.wheel_base_scale") {
    robot.odometry.wheel_base_scale = v;
  } else if (name == "crowd.size") {
    auto& walkers = s.sim.config.crowd.walkers;
    const auto n = static_cast<std::size_t>(v);
    if (n > walkers.size()) {
      r.error = "the scenario has only " + std::to_string(walkers.size()) + " pedestrians";
    } else {
      walkers.resize(n);  // keeps the first n walkers in file order
    }
  }
  r.scenario = std::move(s);
  return r;
}

}  // namespace dsloc
