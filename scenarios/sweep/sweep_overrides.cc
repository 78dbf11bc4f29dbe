// Applies sweep overrides to a loaded scenario.
// Source: dsloc sweep schema (scenarios/sweeps/README.md); scenario schema (scenarios/README.md).
#include "scenarios/sweep/sweep_overrides.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace dsloc {
namespace {

enum class Kind { kPercent, kPositive, kFraction, kCount, kNonNegative, kScale };

struct OverrideInfo {
  const char* name;
  Kind kind;
};

// Sorted by name.
constexpr OverrideInfo kOverrides[] = {
    {"crowd.size", Kind::kCount},
    {"laser.noise_sd", Kind::kNonNegative},
    {"odometry.left_wheel_scale", Kind::kScale},
    {"odometry.right_wheel_scale", Kind::kScale},
    {"odometry.slip_k", Kind::kNonNegative},
    {"odometry.wheel_base_scale", Kind::kScale},
    {"samples.global", Kind::kCount},
    {"samples.local", Kind::kCount},
    {"thresholds.corruption_percent", Kind::kPercent},
    {"thresholds.range_error_fraction", Kind::kFraction},
    {"thresholds.reliability_percent", Kind::kPercent},
    {"thresholds.variance_m2", Kind::kPositive},
};

const OverrideInfo* Find(const std::string& name) {
  for (const auto& o : kOverrides) {
    if (name == o.name) return &o;
  }
  return nullptr;
}

}  // namespace

const std::vector<std::string>& SweepOverrideNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const auto& o : kOverrides) n.emplace_back(o.name);
    return n;
  }();
  return names;
}

bool IsSweepOverride(const std::string& name) { return Find(name) != nullptr; }

std::string CheckOverrideValue(const std::string& name, double v) {
  const OverrideInfo* o = Find(name);
  if (o == nullptr) return "a known parameter";
  if (!std::isfinite(v)) return "a finite number";
  switch (o->kind) {
    case Kind::kPercent:
      return v >= 0 && v <= 100 ? "" : "a number in [0, 100]";
    case Kind::kPositive:
      return v > 0 ? "" : "a number > 0";
    case Kind::kFraction:
      return v > 0 && v <= 1 ? "" : "a number in (0, 1]";
    case Kind::kNonNegative:
      return v >= 0 ? "" : "a number >= 0";
    case Kind::kScale:
      return v >= 0.5 && v <= 2.0 ? "" : "a scale factor in [0.5, 2]";
    case Kind::kCount: {
      const bool integral = std::floor(v) == v;
      if (name == "crowd.size")
        return integral && v >= 0 && v <= 10000 ? "" : "an integer in [0, 10000]";
      return integral && v >= 10 && v <= 100000 ? "" : "an integer in [10, 100000]";
    }
  }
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
  LocalizerParams& p = s.localizer;
  RobotDescription& robot = s.sim.config.robot;
  if (name == "thresholds.corruption_percent") {
    p.thresholds.corruption_percent = v;
  } else if (name == "thresholds.reliability_percent") {
    p.thresholds.reliability_percent = v;
  } else if (name == "thresholds.variance_m2") {
    p.thresholds.variance_m2 = v;
  } else if (name == "thresholds.range_error_fraction") {
    p.thresholds.range_error_fraction = v;
  } else if (name == "samples.global") {
    p.counts.global_samples = static_cast<int>(v);
  } else if (name == "samples.local") {
    p.counts.local_samples = static_cast<int>(v);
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
